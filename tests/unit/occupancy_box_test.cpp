// Occupancy boxes tightened to dual cells (tightenOccupancyBoxes): every sample that the
// reference reconstruction gives a non-zero opacity lies in its brick's box, and each box
// is exactly the bounding box of the contributing dual cells, found here by brute force.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reference/sampling.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"

namespace voltra {
namespace {

constexpr int kBrick = 8;

// Three blobs and some noise, odd dimensions so that the last bricks are partial.
double blobValue(glm::dvec3 p, std::mt19937& noise) {
  const glm::dvec3 centres[] = {{9.0, 8.0, 7.0}, {27.0, 20.0, 15.0}, {20.0, 6.0, 18.0}};
  double v = 0.0;
  for (const glm::dvec3& c : centres) v += std::exp(-glm::dot(p - c, p - c) / 30.0);
  return v + std::uniform_real_distribution<double>(0.0, 0.05)(noise);
}

Volume blobVolume(const std::string& kind) {
  const glm::ivec3 dims(37, 29, 23);
  std::mt19937 noise(7);
  if (kind == "sparse") {
    Volume volume = Volume::sparse(dims, 0.0f);
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x) volume.setSparseValue({x, y, z}, float(blobValue({x, y, z}, noise)));
    return volume;
  }
  const VoxelType type = kind == "uint8" ? VoxelType::kUint8 : kind == "int16" ? VoxelType::kInt16 : VoxelType::kFloat32;
  const double scale = kind == "uint8" ? 250.0 : kind == "int16" ? 30000.0 : 1.0;
  const double offset = kind == "int16" ? -15000.0 : 0.0;
  Volume volume(dims, type);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const double value = offset + scale * blobValue({x, y, z}, noise);
        volume.setRawValue(volume.index(x, y, z), type == VoxelType::kFloat32 ? value : std::round(value));
      }
  return volume;
}

// Opacity in a band of windowed values only: transparent both below and above it.
TransferLut bandTable() {
  return bakeTransferLut(TransferFunction({{0.0, {1, 1, 1, 0}},
                                           {0.35, {1, 1, 1, 0}},
                                           {0.45, {1, 1, 1, 0.5}},
                                           {0.6, {1, 1, 1, 0}},
                                           {1.0, {1, 1, 1, 0}}}),
                         256, 1.0);
}

struct BlobScene {
  Volume volume;
  BrickLayout layout;
  CellRanges cells;
  TransferLut lut;
  WindowMap window;
  SkipCriteria criteria;

  explicit BlobScene(const std::string& kind)
      : volume(blobVolume(kind)),
        layout(makeBrickLayout(volume.dims(), kBrick, 1)),
        cells(computeCellRanges(volume, 4)),
        lut(bandTable()) {
    const ValueRange range = volume.range();
    window = makeWindowMap(volume, range.min + 0.05 * (range.max - range.min), range.max);
    criteria = {.rule = SkipRule::kTransparent, .lut = &lut, .window = window};
  }
};

// Brute force: the bounding box, in half voxels from the brick origin, of the dual cells
// meeting the brick whose eight corners' range has opacity (none: the box is kept).
std::pair<glm::ivec3, glm::ivec3> contributingDualCells(const BlobScene& s, glm::ivec3 brick, bool& any) {
  const glm::ivec3 origin = brick * kBrick, last = s.volume.dims() - 1;
  glm::ivec3 lo(1 << 20), hi(-(1 << 20));
  any = false;
  for (int z = origin.z - 1; z <= std::min(origin.z + kBrick - 1, last.z); ++z)
    for (int y = origin.y - 1; y <= std::min(origin.y + kBrick - 1, last.y); ++y)
      for (int x = origin.x - 1; x <= std::min(origin.x + kBrick - 1, last.x); ++x) {
        double vmin = 1e300, vmax = -1e300;
        for (int c = 0; c < 8; ++c) {
          const glm::ivec3 v = glm::clamp(glm::ivec3(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)), glm::ivec3(0), last);
          vmin = std::min(vmin, s.volume.storageValueAt(v));
          vmax = std::max(vmax, s.volume.storageValueAt(v));
        }
        if (s.lut.maxOpacity(s.window.apply(vmin), s.window.apply(vmax)) <= 0.0) continue;
        any = true;
        const glm::ivec3 i = glm::ivec3(x, y, z) - origin;
        lo = glm::min(lo, 2 * i + 1);
        hi = glm::max(hi, 2 * i + 3);
      }
  const glm::ivec3 extent = 2 * glm::min(glm::ivec3(kBrick), s.volume.dims() - origin);  // the brick within the volume
  return {glm::clamp(lo, glm::ivec3(0), extent), glm::clamp(hi, glm::ivec3(0), extent)};
}

glm::ivec3 halfVoxels(uint32_t packed) { return glm::ivec3(unpackHalfVoxels(packed) * 2.0); }

class TightBoxes : public ::testing::TestWithParam<std::string> {};

TEST_P(TightBoxes, AreTheBoundingBoxOfTheContributingDualCells) {
  const BlobScene s(GetParam());
  const BrickPlan cellPlan = planBricks(s.layout, s.cells, s.criteria, true);
  BrickPlan plan = cellPlan;
  tightenOccupancyBoxes(s.volume, s.layout, s.cells, s.criteria, plan);
  std::size_t shrunk = 0;
  for (std::size_t b = 0; b < s.layout.brickCount(); ++b) {
    ASSERT_EQ(plan.resident[b], cellPlan.resident[b]);
    if (!plan.resident[b]) continue;
    bool any = false;
    const auto [lo, hi] = contributingDualCells(s, s.layout.brickCoord(b), any);
    if (!any) {
      EXPECT_EQ(plan.occupancyLo[b], cellPlan.occupancyLo[b]) << "brick " << b;
      EXPECT_EQ(plan.occupancyHi[b], cellPlan.occupancyHi[b]) << "brick " << b;
      continue;
    }
    EXPECT_EQ(halfVoxels(plan.occupancyLo[b]), lo) << "brick " << b;
    EXPECT_EQ(halfVoxels(plan.occupancyHi[b]), hi) << "brick " << b;
    // Never larger than the cells' box.
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(halfVoxels(plan.occupancyLo[b]), halfVoxels(cellPlan.occupancyLo[b]))));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(halfVoxels(plan.occupancyHi[b]), halfVoxels(cellPlan.occupancyHi[b]))));
    shrunk += plan.occupancyLo[b] != cellPlan.occupancyLo[b] || plan.occupancyHi[b] != cellPlan.occupancyHi[b];
  }
  EXPECT_GT(cellPlan.residentCount, 0u);
  EXPECT_LT(cellPlan.residentCount, s.layout.brickCount());
  EXPECT_GT(shrunk, cellPlan.residentCount / 2);  // the test must exercise the tightening
}

// Every point of a quarter-voxel lattice (which holds the dual cells' faces) where the
// reference reconstruction has opacity lies in the box of its brick, trilinear and nearest.
TEST_P(TightBoxes, HoldEverySampleWithOpacity) {
  const BlobScene s(GetParam());
  BrickPlan plan = planBricks(s.layout, s.cells, s.criteria, true);
  tightenOccupancyBoxes(s.volume, s.layout, s.cells, s.criteria, plan);
  for (const Interpolation interpolation : {Interpolation::kTrilinear, Interpolation::kNearest}) {
    const reference::VolumeSampler sampler(s.volume, interpolation, GradientMethod::kStored);
    std::size_t visible = 0, outside = 0;
    const glm::ivec3 dims = s.volume.dims();
    for (int z = 0; z < 4 * dims.z; ++z)
      for (int y = 0; y < 4 * dims.y; ++y)
        for (int x = 0; x < 4 * dims.x; ++x) {
          const glm::dvec3 p = 0.25 * glm::dvec3(x, y, z);
          if (s.lut.lookup(s.window.apply(sampler.value(p))).a <= 0.0) continue;
          ++visible;
          const glm::ivec3 brick = glm::min(glm::ivec3(glm::floor(p / double(kBrick))), s.layout.grid - 1);
          const std::size_t b = s.layout.brickIndex(brick);
          const glm::dvec3 origin(brick * kBrick);
          const bool inside = plan.resident[b] &&
                              glm::all(glm::greaterThanEqual(p, origin + unpackHalfVoxels(plan.occupancyLo[b]))) &&
                              glm::all(glm::lessThanEqual(p, origin + unpackHalfVoxels(plan.occupancyHi[b])));
          if (!inside && ++outside <= 5) ADD_FAILURE() << "sample at (" << p.x << ", " << p.y << ", " << p.z << ") outside brick " << b;
        }
    EXPECT_EQ(outside, 0u);
    EXPECT_GT(visible, 1000u);
  }
}

INSTANTIATE_TEST_SUITE_P(Types, TightBoxes, ::testing::Values("uint8", "int16", "float32", "sparse"),
                         [](const auto& test) { return test.param; });

TEST(TightBoxesRule, LeaveOtherRulesAndSkippingOffAlone) {
  const BlobScene s("uint8");
  for (const SkipRule rule : {SkipRule::kTransparentBelowMax, SkipRule::kTransparentAboveMin, SkipRule::kZero}) {
    SkipCriteria criteria = s.criteria;
    criteria.rule = rule;
    const BrickPlan before = planBricks(s.layout, s.cells, criteria, true);
    BrickPlan after = before;
    tightenOccupancyBoxes(s.volume, s.layout, s.cells, criteria, after);
    EXPECT_EQ(after.occupancyLo, before.occupancyLo);
    EXPECT_EQ(after.occupancyHi, before.occupancyHi);
  }
  const BrickPlan off = planBricks(s.layout, s.cells, s.criteria, false);
  BrickPlan after = off;
  tightenOccupancyBoxes(s.volume, s.layout, s.cells, s.criteria, after);
  EXPECT_EQ(after.occupancyLo, off.occupancyLo);
  EXPECT_EQ(after.occupancyHi, off.occupancyHi);
}

}  // namespace
}  // namespace voltra
