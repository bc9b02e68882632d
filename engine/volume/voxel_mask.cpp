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

VoxelMask voxelMask(glm::ivec3 dims, const std::function<bool(glm::ivec3)>& holds) {
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(std::numeric_limits<int>::min());
  const auto each = [&](const auto& visit) {
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x) visit(glm::ivec3(x, y, z));
  };
  each([&](glm::ivec3 v) {
    if (!holds(v)) return;
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  });
  VoxelMask mask;
  if (lo.x > hi.x) return mask;
  mask.origin = lo - 1;
  mask.extent = hi - lo + 3;
  mask.values.assign(std::size_t(mask.extent.x) * mask.extent.y * mask.extent.z, 0);
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const glm::ivec3 local = glm::ivec3(x, y, z) - mask.origin;
        if (holds({x, y, z}))
          mask.values[(std::size_t(local.z) * mask.extent.y + local.y) * mask.extent.x + local.x] = 255;
      }
  return mask;
}

}  // namespace voltra
