// A set of voxels as an 8-bit volume over their bounding box, with a border of one empty
// voxel on every side so that trilinear reconstruction falls to zero at the box's faces:
// 255 for a voxel of the set, 0 elsewhere (a neighbourhood to highlight, uploaded as an
// R8_UNORM image; render/mask_image.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace voltra {

struct VoxelMask {
  glm::ivec3 origin{0};         // index of the box's first voxel (the border's, so it may be -1)
  glm::ivec3 extent{0};         // voxels per axis, border included; 0 for an empty set
  std::vector<uint8_t> values;  // x fastest

  bool empty() const { return values.empty(); }
  // 1 for a voxel of the set, 0 for any other (outside the box too).
  double at(glm::ivec3 voxel) const;
};

VoxelMask voxelMask(std::span<const glm::ivec3> voxels);

// The voxels of a grid of `dims` that `holds`, without a list of them (two passes: the box,
// then the mask), for sets as large as the volume.
VoxelMask voxelMask(glm::ivec3 dims, const std::function<bool(glm::ivec3)>& holds);

}  // namespace voltra
