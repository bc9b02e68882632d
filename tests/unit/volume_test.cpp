// Volumes: storage mapping, ranges, non-finite voxels, indices, geometry, generators.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "volume/bricking.hpp"
#include "volume/generate.hpp"
#include "volume/volume.hpp"

namespace voltra {
namespace {

TEST(Volume, StorageValuesMapIntegerTypesExactly) {
  Volume u8({2, 1, 1}, VoxelType::kUint8);
  u8.as<uint8_t>()[0] = 0;
  u8.as<uint8_t>()[1] = 255;
  EXPECT_EQ(u8.storageValue(0), 0.0);
  EXPECT_EQ(u8.storageValue(1), 1.0);
  Volume i16({2, 1, 1}, VoxelType::kInt16);
  i16.as<int16_t>()[0] = -32768;
  i16.as<int16_t>()[1] = 1000;
  EXPECT_EQ(i16.storageValue(0), 0.0);
  EXPECT_DOUBLE_EQ(i16.storageValue(1), 33768.0 / 65535.0);
  // The window map composes with the storage map: raw 1000 in window [0, 2000] is 0.5.
  const WindowMap window = makeWindowMap(i16, 0.0, 2000.0);
  EXPECT_NEAR(window.apply(i16.storageValue(1)), 0.5, 1e-12);
  EXPECT_THROW(makeWindowMap(i16, 5.0, 5.0), Error);
}

TEST(Volume, NonFiniteVoxelsBecomeTheMinimumAndAreCounted) {
  Volume volume({4, 1, 1}, VoxelType::kFloat32);
  auto v = volume.as<float>();
  v[0] = 2.0f;
  v[1] = std::numeric_limits<float>::quiet_NaN();
  v[2] = -std::numeric_limits<float>::infinity();
  v[3] = 5.0f;
  EXPECT_EQ(volume.range().min, 2.0);
  EXPECT_EQ(volume.range().max, 5.0);
  EXPECT_EQ(volume.sanitizeNonFinite(), 2u);
  EXPECT_EQ(volume.rawValue(1), 2.0);
  EXPECT_EQ(volume.rawValue(2), 2.0);
  EXPECT_EQ(volume.storageValue(3), 1.0);
}

TEST(Volume, RejectsDegenerateAndOverflowingDimensions) {
  EXPECT_THROW(Volume({0, 4, 4}, VoxelType::kUint8), Error);
  EXPECT_THROW(Volume({4, -1, 4}, VoxelType::kUint8), Error);
  EXPECT_THROW(Volume({2000000000, 2000000000, 2000000000}, VoxelType::kFloat32), Error);
}

TEST(Volume, GridOfInvertsTheIndex) {
  const Volume volume({5, 3, 4}, VoxelType::kUint8);
  std::size_t visited = 0;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x, ++visited) {
        EXPECT_EQ(volume.index(x, y, z), visited);
        EXPECT_EQ(Volume::gridOf(volume.index(x, y, z), volume.dims()), glm::ivec3(x, y, z));
      }
  // Past 2^32 voxels (the index as 64 bits, not the voxel records' 32).
  const glm::ivec3 big(3000, 2000, 1000);
  EXPECT_EQ(Volume::gridOf(std::size_t(2999) + 3000 * (std::size_t(1999) + 2000 * std::size_t(999)), big),
            glm::ivec3(2999, 1999, 999));
}

TEST(Volume, GeometryHonoursSpacingAndDirection) {
  Volume volume({4, 4, 4}, VoxelType::kUint8);
  volume.spacing = {0.5, 2.0, 3.0};
  EXPECT_EQ(volume.voxelUnit(), 0.5);
  volume.direction = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  const glm::dvec3 world = volume.indexToWorld() * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(world.y, 0.5, 1e-15);
  EXPECT_NEAR(world.x, 0.0, 1e-15);
}

TEST(Generators, MatchTheirFunctionsAtVoxelCentres) {
  const Volume ml = generateVolume("marschner-lobb", {41, 41, 41});
  const glm::dvec3 x = 2.0 * (glm::dvec3(3, 17, 29) + 0.5) / 41.0 - 1.0;
  EXPECT_NEAR(ml.rawValue(ml.index(3, 17, 29)), marschnerLobb(x), 1e-7);
  const Volume ramp = generateVolume("ramp", {10, 2, 2}, 1.0, VoxelType::kUint8);
  EXPECT_EQ(ramp.rawValue(ramp.index(9, 0, 0)), std::round(0.95 * 255));
  const Volume constant = generateVolume("constant", {3, 3, 3}, 0.25);
  EXPECT_EQ(constant.range().min, 0.25);
  EXPECT_EQ(constant.range().max, 0.25);
  EXPECT_THROW(generateVolume("torus", {4, 4, 4}), Error);
}

}  // namespace
}  // namespace voltra
