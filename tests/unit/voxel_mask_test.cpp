// A VoxelMask (volume/voxel_mask.hpp), the reference's read of it
// (reference/voxel_mask_sampling.hpp) and the tint (reference/highlight.hpp): the mask's box
// is the set's bounding box and a border of one empty voxel, it holds exactly the set, and
// reconstructed it is 1 at a voxel of the set, 0 far from it, and the trilinear blend between.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "reference/highlight.hpp"
#include "reference/voxel_mask_sampling.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra {
namespace {

TEST(VoxelMask, HoldsExactlyTheSetInItsBoxWithAnEmptyBorder) {
  const std::vector<glm::ivec3> set = {{2, 3, 4}, {5, 3, 4}, {2, 7, 6}};
  const VoxelMask mask = voxelMask(set);
  EXPECT_EQ(mask.origin, glm::ivec3(1, 2, 3));
  EXPECT_EQ(mask.extent, glm::ivec3(6, 7, 5));
  ASSERT_EQ(mask.values.size(), 6u * 7u * 5u);
  std::size_t held = 0;
  for (int z = -1; z < 10; ++z)
    for (int y = -1; y < 11; ++y)
      for (int x = -1; x < 9; ++x) {
        const glm::ivec3 v(x, y, z);
        const bool in = std::find(set.begin(), set.end(), v) != set.end();
        EXPECT_EQ(mask.at(v), in ? 1.0 : 0.0) << x << " " << y << " " << z;
        held += in;
      }
  EXPECT_EQ(held, set.size());
  // The same set from a predicate over a grid.
  const VoxelMask scanned =
      voxelMask(glm::ivec3(9, 9, 9), [&](glm::ivec3 v) { return std::find(set.begin(), set.end(), v) != set.end(); });
  EXPECT_EQ(scanned.origin, mask.origin);
  EXPECT_EQ(scanned.extent, mask.extent);
  EXPECT_EQ(scanned.values, mask.values);
  EXPECT_TRUE(voxelMask(glm::ivec3(4, 4, 4), [](glm::ivec3) { return false; }).empty());
  const VoxelMask none = voxelMask(std::span<const glm::ivec3>{});
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.at({0, 0, 0}), 0.0);
}

TEST(VoxelMask, ReconstructedAsTheVolumeIs) {
  std::vector<glm::ivec3> block;  // voxels [0, 2)^3
  for (int i = 0; i < 8; ++i) block.push_back({i & 1, (i >> 1) & 1, i >> 2});
  const VoxelMask mask = voxelMask(block);
  using reference::maskWeight;
  for (const Interpolation interpolation : {Interpolation::kNearest, Interpolation::kTrilinear}) {
    EXPECT_EQ(maskWeight(mask, {1.0, 1.0, 1.0}, interpolation), 1.0);  // between four centres of the set
    EXPECT_EQ(maskWeight(mask, {0.5, 1.5, 0.5}, interpolation), 1.0);  // a centre
    EXPECT_EQ(maskWeight(mask, {5.5, 0.5, 0.5}, interpolation), 0.0);  // beyond the box
    EXPECT_EQ(maskWeight(mask, {-3.0, 0.5, 0.5}, interpolation), 0.0);
  }
  // Halfway from the last centre of the set to the first outside it, along x.
  EXPECT_DOUBLE_EQ(maskWeight(mask, {2.0, 0.5, 0.5}, Interpolation::kTrilinear), 0.5);
  EXPECT_DOUBLE_EQ(maskWeight(mask, {2.0, 2.0, 0.5}, Interpolation::kTrilinear), 0.25);
  EXPECT_EQ(maskWeight(mask, {1.99, 0.5, 0.5}, Interpolation::kNearest), 1.0);
  EXPECT_EQ(maskWeight(mask, {2.01, 0.5, 0.5}, Interpolation::kNearest), 0.0);
  // The tint: the strength times the weight of the way to the highlight colour.
  EXPECT_LT(
      glm::length(reference::highlightedColor({0.2, 0.4, 0.6}, {1.0, 0.0, 1.0}, 0.5, 1.0) - glm::dvec3(0.6, 0.2, 0.8)),
      1e-15);
  EXPECT_EQ(reference::highlightedColor({0.2, 0.4, 0.6}, {1.0, 0.0, 1.0}, 0.5, 0.0), glm::dvec3(0.2, 0.4, 0.6));
}

}  // namespace
}  // namespace voltra
