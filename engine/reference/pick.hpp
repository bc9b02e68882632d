// Picking on the volume: the pixel's camera ray (the raycaster's, reference/ray.hpp) walked
// through the voxel grid on the CPU in double precision, to the first voxel whose classified
// opacity exceeds a threshold. The viewer centres the trajectories' sphere there.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::reference {

struct PickedVoxel {
  glm::ivec3 voxel{0};
  glm::dvec3 centre{0.0};  // the voxel's centre, world space: a sphere there holds the voxel
  glm::dvec3 entry{0.0};   // where the ray enters the voxel (or starts, inside it), world space
  double distance = 0.0;   // world units from the ray's start to `entry`
};

// `pixel` in the scene's image, continuous: (0, 0) its top-left corner, (x + 0.5, y + 0.5)
// the centre of pixel (x, y). Each voxel is classified by the transfer function's opacity at
// its windowed value (nearest neighbour, the voxel as a cell [i, i + 1)); the first voxel
// along the ray with opacity > `threshold` is returned, nothing where the ray misses the
// volume or passes only clearer voxels. A camera inside the volume starts at its eye.
// `scene` has its defaults resolved (camera, window).
std::optional<PickedVoxel> pickVoxel(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                                     glm::dvec2 pixel, double threshold);

}  // namespace voltra::reference
