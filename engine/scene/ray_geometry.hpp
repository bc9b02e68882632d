// The camera in the volume's index space, in double precision: what the raycaster's
// parameter block holds (as float) and what the CPU reference traces. Rays are
// p(t) = origin + t * direction with t in world units along a unit world direction.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "scene/view_frame.hpp"

namespace voltra {

class Volume;

struct RayGeometry {
  ViewFrame frame;         // world space
  glm::dvec3 origin{0.0};  // eye (perspective) or image-plane centre (orthographic), index space
  // Rays may start `shift` world units from the eye along themselves without missing
  // anything: every point of the volume is at least that far along the view axis.
  double shift = 0.0;
  glm::dvec3 shiftedOrigin{0.0};  // origin + shift * forward, index space
  glm::dvec3 forward{0.0};        // A^-1 frame.forward: index units per world unit
  glm::dvec3 right{0.0};
  glm::dvec3 up{0.0};
  glm::dmat3 gradientToWorld{1.0};  // A^-T times the voxel unit
  double voxelUnit = 1.0;           // world length of one voxel
  double stepWorld = 0.5;           // step in world units
  glm::dvec3 boxMax{0.0};           // the volume's box in index space is [0, boxMax]
};

RayGeometry makeRayGeometry(const Scene& scene, const Volume& volume, const CameraSettings& camera);

}  // namespace voltra
