// The brick-size choice ("brick_size": "auto"): its two integrals against closed forms,
// and the choices they lead to on volumes whose best brick size is known.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "volume/brick_size.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

// A transfer function transparent below 0.5 and opaque above it.
struct Classified {
  TransferLut lut = bakeTransferLut(
      TransferFunction({{0.0, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0}}, {0.51, {1, 1, 1, 1}}, {1.0, {1, 1, 1, 1}}}), 256,
      1.0);
  SkipCriteria criteria(const Volume& volume) const {
    return {.rule = SkipRule::kTransparent, .lut = &lut, .window = makeWindowMap(volume, 0.0, 1.0)};
  }
};

Volume filled(glm::ivec3 dims, float value) {
  Volume volume(dims, VoxelType::kFloat32);
  for (float& v : volume.as<float>()) v = value;
  return volume;
}

// Opaque cubes of `side` voxels at the eight corners of an otherwise transparent volume.
Volume cornerCubes(int n, int side) {
  Volume volume = filled({n, n, n}, 0.0f);
  auto v = volume.as<float>();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const auto corner = [&](int i) { return i < side || i >= n - side; };
        if (corner(x) && corner(y) && corner(z)) v[volume.index(x, y, z)] = 1.0f;
      }
  return volume;
}

TEST(BrickSize, IntegralsOfAFullVolumeHaveClosedForms) {
  // Everything opaque: every brick is resident and wholly occupied, so the samples are the
  // volume over the step whatever the brick size, and n^3 / B bricks of mean projected
  // area 3 B^2 / 2 are crossed: 3 n^3 / (2 B).
  const Volume volume = filled({128, 128, 64}, 1.0f);
  const Classified tf;
  const BrickSizeChoice choice =
      chooseBrickSize(volume.dims(), 1, computeCellRanges(volume, 8), tf.criteria(volume), true, 0.5);
  ASSERT_EQ(choice.candidates.size(), 3u);  // 32, 64, 128: 128 holds the longest side
  for (const auto& c : choice.candidates) {
    SCOPED_TRACE(c.brickSize);
    EXPECT_DOUBLE_EQ(c.sampleVolume, 128.0 * 128 * 64);
    if (c.brickSize <= 64) {
      EXPECT_DOUBLE_EQ(c.crossingArea, 1.5 * 128.0 * 128 * 64 / c.brickSize);
    }
    EXPECT_TRUE(c.withinMemory);
  }
  // One 128^3 brick is clipped to 128 x 128 x 64: mean projected area (128^2 + 2 * 128 * 64) / 2.
  EXPECT_DOUBLE_EQ(choice.candidates.back().crossingArea, 0.5 * (128.0 * 128 + 2 * 128.0 * 64));
  // Nothing to skip: the fewest crossings win.
  EXPECT_EQ(choice.brickSize, 128);

  // Sides that are not multiples of the cell size: the boxes, in whole cells, are clipped
  // to the volume (rays take no samples outside it).
  const Volume odd = filled({100, 90, 70}, 1.0f);
  for (const auto& c :
       chooseBrickSize(odd.dims(), 1, computeCellRanges(odd, 8), tf.criteria(odd), true, 0.5).candidates) {
    EXPECT_DOUBLE_EQ(c.sampleVolume, 100.0 * 90 * 70) << c.brickSize;
  }
}

TEST(BrickSize, MemoryBoundsTheBricksAroundSmallObjects) {
  // Opaque 12^3 cubes in the corners of a sparse 1024^3 volume. Their occupied cells, with
  // the trilinear margin, are 16^3 boxes in bricks of 32, 64, 128 and 256 alike, which
  // cross less often the larger they are; but eight 130^3 or 258^3 slots hold mostly empty
  // texels: over both twice the texels of 32^3 bricks and the 8 Mi texels allowed anyway.
  const int n = 1024;
  Volume volume = Volume::sparse({n, n, n}, 0.0f);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 lo((corner & 1) ? n - 12 : 0, (corner & 2) ? n - 12 : 0, (corner & 4) ? n - 12 : 0);
    volume.fillSparseBox(lo, lo + 12, 1.0f);
  }
  const Classified tf;
  const CellRanges cells = computeCellRanges(volume, 8);
  const BrickSizeChoice choice = chooseBrickSize(volume.dims(), 1, cells, tf.criteria(volume), true, 0.5);
  ASSERT_EQ(choice.candidates.size(), 4u);  // 32 .. 256, the largest candidate
  for (const auto& c : choice.candidates) {
    SCOPED_TRACE(c.brickSize);
    EXPECT_DOUBLE_EQ(c.sampleVolume, 8 * 16.0 * 16 * 16);
    EXPECT_DOUBLE_EQ(c.residentTexels, 8 * std::pow(c.brickSize + 2.0, 3.0));
    EXPECT_EQ(c.withinMemory, c.brickSize <= 64);
    // Eight resident bricks, each wholly inside the volume; every other crossing is empty,
    // and costs half as much as a resident one (brick_size.cpp).
    const double residentArea = 8 * 1.5 * c.brickSize * c.brickSize;
    EXPECT_DOUBLE_EQ(c.emptyCrossingArea, c.crossingArea - residentArea);
    EXPECT_DOUBLE_EQ(c.cost, c.sampleVolume / 0.5 + 3.0 * residentArea + 1.5 * c.emptyCrossingArea);
    if (c.brickSize > 32) {
      EXPECT_LT(c.cost, choice.candidates.front().cost);
    }
  }
  EXPECT_EQ(choice.brickSize, 64);
}

TEST(BrickSize, CoarseStepsTradeSkippingForFewerCrossings) {
  // Opaque where x + y < 128 in a 128 x 128 x 64 volume: 32^3 bricks follow the diagonal
  // more closely than 64^3 ones (fewer samples), 64^3 bricks are crossed half as often.
  Volume volume = filled({128, 128, 64}, 0.0f);
  auto v = volume.as<float>();
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x + y < 128; ++x) v[volume.index(x, y, z)] = 1.0f;
  const Classified tf;
  const CellRanges cells = computeCellRanges(volume, 8);
  const BrickSizeChoice fine = chooseBrickSize(volume.dims(), 1, cells, tf.criteria(volume), true, 0.5);
  const BrickSizeChoice coarse = chooseBrickSize(volume.dims(), 1, cells, tf.criteria(volume), true, 8.0);
  ASSERT_EQ(fine.candidates.size(), 3u);
  EXPECT_LT(fine.candidates[0].sampleVolume, fine.candidates[1].sampleVolume);
  EXPECT_DOUBLE_EQ(fine.candidates[0].crossingArea, 2 * fine.candidates[1].crossingArea);
  EXPECT_DOUBLE_EQ(fine.candidates[2].sampleVolume, 128.0 * 128 * 64);  // one brick: its box is everything
  for (const auto& c : fine.candidates) EXPECT_TRUE(c.withinMemory);
  EXPECT_EQ(fine.brickSize, 32);
  EXPECT_EQ(coarse.brickSize, 64);
}

TEST(BrickSize, MergedBoxesAreThoseOfPlanningEachSize) {
  // The larger candidates' boxes are merged from the 32^3 plan's; planning each size from
  // the cells must give the same sample volumes and resident counts.
  const Volume volume = generateVolume("marschner-lobb", {150, 97, 70});
  const TransferLut lut = bakeTransferLut(
      TransferFunction({{0.0, {1, 1, 1, 0}}, {0.62, {1, 1, 1, 0}}, {0.7, {1, 1, 1, 0.5}}, {1.0, {1, 1, 1, 0.5}}}), 256,
      1.0);
  const SkipCriteria criteria{.rule = SkipRule::kTransparent, .lut = &lut, .window = makeWindowMap(volume, 0.0, 1.0)};
  const CellRanges cells = computeCellRanges(volume, 8);
  for (bool skipping : {true, false}) {
    const BrickSizeChoice choice = chooseBrickSize(volume.dims(), 1, cells, criteria, skipping, 1.0);
    ASSERT_EQ(choice.candidates.size(), 4u);  // 32 .. 256 (150 voxels)
    for (const auto& c : choice.candidates) {
      const BrickLayout layout = makeBrickLayout(volume.dims(), c.brickSize, 1);
      const BrickPlan plan = planBricks(layout, cells, criteria, skipping);
      double sampleVolume = 0.0;
      for (std::size_t b = 0; b < layout.brickCount(); ++b) {
        if (!plan.resident[b]) continue;
        double v = 1.0;
        const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]);
        for (int axis = 0; axis < 3; ++axis) {
          const double origin = layout.brickCoord(b)[axis] * c.brickSize;
          const double lo = std::min(origin + 0.5 * box.lo[axis], double(volume.dims()[axis]));
          const double hi = std::min(origin + 0.5 * box.hi[axis], double(volume.dims()[axis]));
          v *= hi - lo;
        }
        sampleVolume += v;
      }
      SCOPED_TRACE(c.brickSize);
      EXPECT_DOUBLE_EQ(c.sampleVolume, sampleVolume);
      EXPECT_DOUBLE_EQ(c.residentTexels, double(plan.residentCount) * std::pow(c.brickSize + 2.0, 3.0));
      if (skipping && c.brickSize == 32) {
        EXPECT_LT(plan.residentCount, layout.brickCount()) << "the test must skip something";
      }
    }
  }
}

TEST(BrickSize, SkippingOffSamplesEverythingAndRefusesBadInput) {
  const Volume volume = cornerCubes(64, 4);
  const Classified tf;
  const CellRanges cells = computeCellRanges(volume, 8);
  const BrickSizeChoice off = chooseBrickSize(volume.dims(), 1, cells, tf.criteria(volume), false, 1.0);
  ASSERT_EQ(off.candidates.size(), 2u);
  EXPECT_DOUBLE_EQ(off.candidates[0].sampleVolume, 64.0 * 64 * 64);
  EXPECT_EQ(off.brickSize, 64);
  EXPECT_THROW(chooseBrickSize(volume.dims(), 1, cells, tf.criteria(volume), true, 0.0), Error);
  EXPECT_THROW(chooseBrickSize(volume.dims(), 1, computeCellRanges(volume, 64), tf.criteria(volume), true, 1.0), Error);
}

}  // namespace
}  // namespace voltra
