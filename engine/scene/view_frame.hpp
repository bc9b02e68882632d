// The camera as an orthonormal world frame plus the image plane's half extent, in
// double precision; the raycaster's parameters and the CPU reference both start here.
// Image row 0 is the top; image x grows along `right` = forward x up.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace voltra {

struct ViewFrame {
  bool perspective = true;
  glm::dvec3 eye{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};
  glm::dvec3 right{1.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // Half extent of the image plane along right and up: tan(fov/2) (times the aspect for
  // x) for perspective, world units for orthographic.
  glm::dvec2 halfExtent{1.0};
};

// Needs resolved defaults (eye, target, ortho height).
ViewFrame makeViewFrame(const CameraSettings& camera, int width, int height);

// The camera after `degrees` of azimuth about the up axis through the target.
CameraSettings orbitCamera(const CameraSettings& camera, double degrees);

}  // namespace voltra
