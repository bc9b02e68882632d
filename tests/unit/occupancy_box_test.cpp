// Occupancy boxes (empty_space.hpp): each brick's contributing cells split into two
// parts at the cell plane that leaves the least volume, found here by trying every plane;
// the parts tightened to dual cells (tightenOccupancyBoxes) are exactly the bounding boxes
// of the contributing dual cells on their side, found by brute force; every sample that
// the reference reconstruction gives a non-zero opacity lies in a part as the raycaster
// reads it back from the page table.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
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
  const VoxelType type = kind == "uint8"   ? VoxelType::kUint8
                         : kind == "int16" ? VoxelType::kInt16
                                           : VoxelType::kFloat32;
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
// meeting `region` (half voxels from the brick origin) whose eight corners' range has
// opacity, clipped to the region and the volume (none: `any` false).
HalfVoxelBox contributingDualCells(const BlobScene& s, glm::ivec3 brick, HalfVoxelBox region, bool& any) {
  const glm::ivec3 origin = brick * kBrick, last = s.volume.dims() - 1;
  glm::ivec3 lo(1 << 20), hi(-(1 << 20));
  any = false;
  for (int z = origin.z - 1; z <= std::min(origin.z + kBrick - 1, last.z); ++z)
    for (int y = origin.y - 1; y <= std::min(origin.y + kBrick - 1, last.y); ++y)
      for (int x = origin.x - 1; x <= std::min(origin.x + kBrick - 1, last.x); ++x) {
        const glm::ivec3 i = glm::ivec3(x, y, z) - origin;  // spans half voxels [2 i + 1, 2 i + 3)
        if (glm::any(glm::lessThanEqual(2 * i + 3, region.lo)) ||
            glm::any(glm::greaterThanEqual(2 * i + 1, region.hi))) {
          continue;
        }
        double vmin = 1e300, vmax = -1e300;
        for (int c = 0; c < 8; ++c) {
          const glm::ivec3 v =
              glm::clamp(glm::ivec3(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)), glm::ivec3(0), last);
          vmin = std::min(vmin, s.volume.storageValueAt(v));
          vmax = std::max(vmax, s.volume.storageValueAt(v));
        }
        if (s.lut.maxOpacity(s.window.apply(vmin), s.window.apply(vmax)) <= 0.0) continue;
        any = true;
        lo = glm::min(lo, 2 * i + 1);
        hi = glm::max(hi, 2 * i + 3);
      }
  const glm::ivec3 extent = 2 * glm::min(glm::ivec3(kBrick), s.volume.dims() - origin);  // the brick within the volume
  return {glm::max(lo, region.lo), glm::min(glm::min(hi, region.hi), extent)};
}

class TightBoxes : public ::testing::TestWithParam<std::string> {};

TEST_P(TightBoxes, AreTheBoundingBoxOfTheContributingDualCells) {
  const BlobScene s(GetParam());
  const BrickPlan cellPlan = planBricks(s.layout, s.cells, s.criteria, true);
  BrickPlan plan = cellPlan;
  tightenOccupancyBoxes(s.volume, s.layout, s.cells, s.criteria, plan);
  const HalfVoxelBox wholeBrick{glm::ivec3(0), glm::ivec3(2 * kBrick)};
  std::size_t shrunk = 0, split = 0;
  for (std::size_t b = 0; b < s.layout.brickCount(); ++b) {
    ASSERT_EQ(plan.resident[b], cellPlan.resident[b]);
    if (!plan.resident[b]) continue;
    const glm::ivec3 brick = s.layout.brickCoord(b);
    bool any = false;
    const HalfVoxelBox all = contributingDualCells(s, brick, wholeBrick, any);
    const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]), cellBox = boundingBox(cellPlan.occupancyParts[b]);
    if (!any) {
      EXPECT_EQ(box, cellBox) << "brick " << b;
      continue;
    }
    EXPECT_EQ(box, all) << "brick " << b;
    // Never larger than the cells' box.
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(box.lo, cellBox.lo)));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(box.hi, cellBox.hi)));
    shrunk += box != cellBox;
    // Each part: the contributing dual cells on its side of the split.
    const OccupancyParts& cellParts = cellPlan.occupancyParts[b];
    split += cellParts[0] != cellParts[1];
    for (int i = 0; i < 2; ++i) {
      bool anyInPart = false;
      const HalfVoxelBox expected = contributingDualCells(s, brick, cellParts[i], anyInPart);
      EXPECT_EQ(plan.occupancyParts[b][i], anyInPart ? expected : cellParts[i]) << "brick " << b << " part " << i;
    }
  }
  EXPECT_GT(cellPlan.residentCount, 0u);
  EXPECT_LT(cellPlan.residentCount, s.layout.brickCount());
  EXPECT_GT(shrunk, cellPlan.residentCount / 2);  // the test must exercise the tightening
  EXPECT_GT(split, 0u);                           // and the split
}

// Every point of a quarter-voxel lattice (which holds the dual cells' faces) where the
// reference reconstruction has opacity lies in a part of its brick as the page table holds
// it, trilinear and nearest.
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
          bool inside = false;
          if (plan.resident[b]) {
            for (const VoxelBox& part : unpackOccupancyParts(packOccupancyParts(plan.occupancyParts[b]))) {
              inside = inside || (glm::all(glm::greaterThanEqual(p, origin + part.lo)) &&
                                  glm::all(glm::lessThanEqual(p, origin + part.hi)));
            }
          }
          if (!inside && ++outside <= 5)
            ADD_FAILURE() << "sample at (" << p.x << ", " << p.y << ", " << p.z << ") outside brick " << b;
        }
    EXPECT_EQ(outside, 0u);
    EXPECT_GT(visible, 1000u);
  }
}

INSTANTIATE_TEST_SUITE_P(Types, TightBoxes, ::testing::Values("uint8", "int16", "float32", "sparse"),
                         [](const auto& test) { return test.param; });

// Brute force over every cell plane of bricks of 4 x 4 x 4 cells: the split leaves the
// least volume in the two bounding boxes of contributing cells (the one box where no plane
// leaves less), and every contributing cell lies in a part.
TEST(OccupancyParts, SplitAtTheCellPlaneThatLeavesLeastVolume) {
  BlobScene s("uint8");
  constexpr int kCellSize = 4, kCells = 4;
  s.layout = makeBrickLayout(s.volume.dims(), kCellSize * kCells, 1);
  const BrickPlan plan = planBricks(s.layout, s.cells, s.criteria, true);
  std::size_t split = 0;
  for (std::size_t b = 0; b < s.layout.brickCount(); ++b) {
    if (!plan.resident[b]) continue;
    const glm::ivec3 firstCell = s.layout.brickCoord(b) * kCells;
    auto contributes = [&](glm::ivec3 c) {
      const glm::ivec3 cell = firstCell + c;
      if (glm::any(glm::greaterThanEqual(cell, s.cells.grid))) return false;
      const std::size_t i = s.cells.cellIndex(cell);
      return s.lut.maxOpacity(s.window.apply(s.cells.min[i]), s.window.apply(s.cells.max[i])) > 0.0;
    };
    // Volume in cells of the bounding box of the contributing cells with c[axis] in [from, to).
    auto boxVolume = [&](int axis, int from, int to) {
      glm::ivec3 lo(kCells), hi(0);
      for (int z = 0; z < kCells; ++z)
        for (int y = 0; y < kCells; ++y)
          for (int x = 0; x < kCells; ++x) {
            const glm::ivec3 c(x, y, z);
            if (c[axis] < from || c[axis] >= to || !contributes(c)) continue;
            lo = glm::min(lo, c);
            hi = glm::max(hi, c + 1);
          }
      const glm::ivec3 e = glm::max(hi - lo, glm::ivec3(0));
      return e.x * e.y * e.z;
    };
    int best = boxVolume(0, 0, kCells);
    for (int axis = 0; axis < 3; ++axis)
      for (int plane = 1; plane < kCells; ++plane)
        best = std::min(best, boxVolume(axis, 0, plane) + boxVolume(axis, plane, kCells));
    const OccupancyParts& parts = plan.occupancyParts[b];
    auto cellsOf = [&](const HalfVoxelBox& part) {
      const glm::ivec3 e = (part.hi - part.lo + 2 * kCellSize - 1) / (2 * kCellSize);  // the last cell may be clipped
      return e.x * e.y * e.z;
    };
    const int volume = parts[0] == parts[1] ? cellsOf(parts[0]) : cellsOf(parts[0]) + cellsOf(parts[1]);
    EXPECT_EQ(volume, best) << "brick " << b;
    split += parts[0] != parts[1];
    for (int z = 0; z < kCells; ++z)
      for (int y = 0; y < kCells; ++y)
        for (int x = 0; x < kCells; ++x) {
          if (!contributes({x, y, z})) continue;
          const glm::ivec3 centre = 2 * kCellSize * glm::ivec3(x, y, z) + kCellSize;  // half voxels
          bool inPart = false;
          for (const HalfVoxelBox& part : parts) {
            inPart =
                inPart || (glm::all(glm::greaterThan(centre, part.lo)) && glm::all(glm::lessThan(centre, part.hi)));
          }
          EXPECT_TRUE(inPart) << "brick " << b << " cell " << x << "," << y << "," << z;
        }
  }
  EXPECT_GT(split, 2u);
}

// The page table's bytes hold each part exactly, for every box a brick of up to 64 voxels
// can have; larger bricks keep the one box, 10 bits per axis.
TEST(OccupancyParts, PackedPartsHoldThePartsExactly) {
  EXPECT_TRUE(pageTableHoldsParts(8));
  EXPECT_TRUE(pageTableHoldsParts(64));
  EXPECT_FALSE(pageTableHoldsParts(128));
  std::mt19937 random(3);
  std::uniform_int_distribution<int> coordinate(0, 2 * kMaxBrickSizeForOccupancyParts);
  for (int trial = 0; trial < 1000; ++trial) {
    OccupancyParts parts;
    for (HalfVoxelBox& part : parts) {
      for (int axis = 0; axis < 3; ++axis) {
        const int a = coordinate(random), b = coordinate(random);
        part.lo[axis] = std::min(a, b);
        part.hi[axis] = std::max(a, b);
      }
    }
    const std::array<VoxelBox, 2> unpacked = unpackOccupancyParts(packOccupancyParts(parts));
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(unpacked[i].lo, 0.5 * glm::dvec3(parts[i].lo));
      EXPECT_EQ(unpacked[i].hi, 0.5 * glm::dvec3(parts[i].hi));
    }
  }
  EXPECT_THROW(packOccupancyParts({HalfVoxelBox{glm::ivec3(0), glm::ivec3(256, 0, 0)}, HalfVoxelBox{}}), Error);
  EXPECT_THROW(packOccupancyParts({HalfVoxelBox{glm::ivec3(-1), glm::ivec3(4)}, HalfVoxelBox{}}), Error);
  // Larger bricks' one box: 10 bits per axis.
  for (const glm::ivec3 corner : {glm::ivec3(0), glm::ivec3(1, 2, 3), glm::ivec3(513, 7, 1023)}) {
    EXPECT_EQ(unpackHalfVoxels(packHalfVoxels(corner)), 0.5 * glm::dvec3(corner));
  }
  EXPECT_THROW(packHalfVoxels(glm::ivec3(1024, 0, 0)), Error);
}

TEST(TightBoxesRule, LeaveOtherRulesAndSkippingOffAlone) {
  const BlobScene s("uint8");
  for (const SkipRule rule : {SkipRule::kTransparentBelowMax, SkipRule::kTransparentAboveMin, SkipRule::kZero}) {
    SkipCriteria criteria = s.criteria;
    criteria.rule = rule;
    const BrickPlan before = planBricks(s.layout, s.cells, criteria, true);
    BrickPlan after = before;
    tightenOccupancyBoxes(s.volume, s.layout, s.cells, criteria, after);
    EXPECT_EQ(after.occupancyParts, before.occupancyParts);
  }
  const BrickPlan off = planBricks(s.layout, s.cells, s.criteria, false);
  BrickPlan after = off;
  tightenOccupancyBoxes(s.volume, s.layout, s.cells, s.criteria, after);
  EXPECT_EQ(after.occupancyParts, off.occupancyParts);
  for (const OccupancyParts& parts : off.occupancyParts) {
    EXPECT_EQ(parts[0], parts[1]);
  }
}

}  // namespace
}  // namespace voltra
