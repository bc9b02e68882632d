#include "volume/voxel_mask.hpp"

#include <limits>

namespace voltra {

double VoxelMask::at(glm::ivec3 voxel) const {
  const glm::ivec3 local = voxel - origin;
  if (empty() || glm::any(glm::lessThan(local, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(local, extent)))
    return 0.0;
  return values[(std::size_t(local.z) * extent.y + local.y) * extent.x + local.x] / 255.0;
}

VoxelMask voxelMask(std::span<const glm::ivec3> voxels) {
  VoxelMask mask;
  if (voxels.empty()) return mask;
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
  for (const glm::ivec3 v : voxels) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  mask.origin = lo - 1;
  mask.extent = hi - lo + 3;
  mask.values.assign(std::size_t(mask.extent.x) * mask.extent.y * mask.extent.z, 0);
  for (const glm::ivec3 v : voxels) {
    const glm::ivec3 local = v - mask.origin;
    mask.values[(std::size_t(local.z) * mask.extent.y + local.y) * mask.extent.x + local.x] = 255;
  }
  return mask;
}

}  // namespace voltra
