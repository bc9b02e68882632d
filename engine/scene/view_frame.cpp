#include "scene/view_frame.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"

namespace voltra {

ViewFrame makeViewFrame(const CameraSettings& camera, int width, int height) {
  if (!camera.eye || !camera.target || !camera.up || !camera.orthoHeight) fail("camera defaults are not resolved");
  ViewFrame frame;
  frame.perspective = camera.projection == Projection::kPerspective;
  frame.eye = *camera.eye;
  frame.forward = glm::normalize(*camera.target - *camera.eye);
  frame.right = glm::normalize(glm::cross(frame.forward, *camera.up));
  frame.up = glm::cross(frame.right, frame.forward);
  const double aspect = double(width) / double(height);
  const double halfHeight =
      frame.perspective ? std::tan(camera.fovDeg * std::numbers::pi / 360.0) : 0.5 * *camera.orthoHeight;
  frame.halfExtent = {halfHeight * aspect, halfHeight};
  return frame;
}

CameraSettings orbitCamera(const CameraSettings& camera, double degrees) {
  CameraSettings orbited = camera;
  if (!camera.eye || !camera.target || !camera.up) fail("camera defaults are not resolved");
  const glm::dmat4 rotation =
      glm::rotate(glm::dmat4(1.0), degrees * std::numbers::pi / 180.0, glm::normalize(*camera.up));
  orbited.eye = *camera.target + glm::dvec3(rotation * glm::dvec4(*camera.eye - *camera.target, 0.0));
  return orbited;
}

}  // namespace voltra
