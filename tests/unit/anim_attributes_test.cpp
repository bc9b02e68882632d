// The animated voxels and their attributes against naive loops written here: the visible
// set equals the splat set's, gradients in world units with anisotropic spacing, levels,
// counts and value ranges, ranks by index, selections.
#include <random>

#include <gtest/gtest.h>

#include "anim/histogram.hpp"
#include "anim/levels.hpp"
#include "anim/representation.hpp"
#include "anim/voxel_attributes.hpp"
#include "plan/classification_tables.hpp"
#include "plan/splat_set.hpp"
#include "scene/scene_json.hpp"
#include "volume/opacity.hpp"

namespace voltra::anim {
namespace {

Volume randomVolume(glm::ivec3 dims, unsigned seed) {
  Volume volume(dims, VoxelType::kUint8);
  std::mt19937 random(seed);
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) volume.setRawValue(i, double(random() % 256));
  return volume;
}

// Transparent below windowed 0.3, so some voxels are hidden.
TransferLut cutLut() {
  return bakeTransferLut(
      TransferFunction({{0.0, {0, 0, 0, 0}}, {0.3, {0, 0, 0, 0}}, {0.31, {1, 1, 1, 0.5}}, {1.0, {1, 1, 1, 0.5}}}), 256,
      1.0);
}

struct Fixture {
  Volume volume = randomVolume({9, 7, 5}, 7);
  WindowMap window = makeWindowMap(volume, 10.0, 240.0);
  TransferLut lut = cutLut();
  VoxelAttributes attributes = computeVoxelAttributes(volume, window, lut, {});
};

TEST(AnimAttributes, AnimatedVoxelsAreTheSplatSetsVoxels) {
  Volume volume = randomVolume({9, 7, 5}, 3);
  nlohmann::json document = nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [9, 7, 5]},
    "render_mode": "splats", "window": [10, 240],
    "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.3, 0, 0, 0, 0], [0.31, 1, 1, 1, 0.5], [1, 1, 1, 1, 0.5]]}})");
  const Scene scene = parseScene(document, ".");
  const ClassificationTables tables = bakeClassificationTables(scene, volume);
  const SplatSet splats = buildSplatSet(scene, volume, tables);
  const VoxelAttributes attributes = computeVoxelAttributes(volume, tables.window, tables.splatLut, {});
  ASSERT_GT(splats.splats.size(), 10u);
  ASSERT_LT(splats.splats.size(), volume.voxelCount());
  ASSERT_EQ(attributes.voxels.size(), splats.splats.size());
  for (std::size_t i = 0; i < splats.splats.size(); ++i) EXPECT_EQ(attributes.voxels[i].index, splats.splats[i].voxel);
}

TEST(AnimAttributes, GradientIsCentralDifferenceInWorldUnitsWithClampedBorders) {
  Volume volume = randomVolume({6, 5, 4}, 11);
  volume.spacing = {1.0, 2.0, 0.5};
  const WindowMap window = makeWindowMap(volume, 0.0, 200.0);
  const TransferLut all = bakeTransferLut(TransferFunction({{0.0, {1, 1, 1, 1}}, {1.0, {1, 1, 1, 1}}}), 16, 1.0);
  const VoxelAttributes attributes = computeVoxelAttributes(volume, window, all, {});
  ASSERT_EQ(attributes.voxels.size(), volume.voxelCount());
  const glm::ivec3 d = volume.dims();
  const auto raw = [&](int x, int y, int z) {
    return volume.rawValue(
        volume.index(std::clamp(x, 0, d.x - 1), std::clamp(y, 0, d.y - 1), std::clamp(z, 0, d.z - 1)));
  };
  double largest = 0.0;
  for (const AnimatedVoxel& v : attributes.voxels) {
    const auto [x, y, z] = std::tuple(v.grid.x, v.grid.y, v.grid.z);
    // Raw differences per world length, then raw -> windowed units (window [0, 200]).
    const double gx = (raw(x + 1, y, z) - raw(x - 1, y, z)) / (2.0 * 1.0);
    const double gy = (raw(x, y + 1, z) - raw(x, y - 1, z)) / (2.0 * 2.0);
    const double gz = (raw(x, y, z + 1) - raw(x, y, z - 1)) / (2.0 * 0.5);
    const double expected = std::sqrt(gx * gx + gy * gy + gz * gz) / 200.0;
    EXPECT_NEAR(v.gradient, expected, 1e-12 * (1.0 + expected));
    EXPECT_NEAR(v.intensity, std::clamp(raw(x, y, z) / 200.0, 0.0, 1.0), 1e-12);
    largest = std::max(largest, expected);
  }
  EXPECT_NEAR(attributes.gradientMax, largest, 1e-12);
}

TEST(AnimAttributes, LevelsCountsAndRangesMatchANaiveLoop) {
  const Fixture f;
  for (const DelayAttribute attribute :
       {DelayAttribute::kX, DelayAttribute::kZ, DelayAttribute::kIntensity, DelayAttribute::kGradient}) {
    const int bins = 16;
    const LevelTable table = quantize(f.attributes, attribute, bins);
    int lowest = 1 << 30, highest = -1;
    const auto binOfNaive = [&](const AnimatedVoxel& v) {
      switch (attribute) {
        case DelayAttribute::kX: return v.grid.x;
        case DelayAttribute::kZ: return v.grid.z;
        case DelayAttribute::kIntensity: return std::min(int(v.intensity * bins), bins - 1);
        default: return std::min(int(v.gradient / f.attributes.gradientMax * bins), bins - 1);
      }
    };
    for (const AnimatedVoxel& v : f.attributes.voxels) {
      lowest = std::min(lowest, binOfNaive(v));
      highest = std::max(highest, binOfNaive(v));
    }
    ASSERT_EQ(table.firstBin, lowest) << nameOf(attribute);
    ASSERT_EQ(table.levelCount(), highest - lowest + 1) << nameOf(attribute);
    for (int q = 0; q < table.levelCount(); ++q) {
      uint64_t count = 0;
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = 0; i < f.attributes.voxels.size(); ++i) {
        const AnimatedVoxel& v = f.attributes.voxels[i];
        if (binOfNaive(v) - lowest != q) continue;
        ++count;
        EXPECT_EQ(table.levelOfVoxel[i], uint32_t(q));
        const double value = attribute == DelayAttribute::kX           ? v.grid.x
                             : attribute == DelayAttribute::kZ         ? v.grid.z
                             : attribute == DelayAttribute::kIntensity ? v.intensity
                                                                       : v.gradient;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
      }
      EXPECT_EQ(table.counts[q], count) << nameOf(attribute) << " level " << q;
      if (count > 0) {
        EXPECT_EQ(table.valueRanges[q].min, lo);
        EXPECT_EQ(table.valueRanges[q].max, hi);
      }
    }
    // D3: the lowest and highest occupied levels are the ends, so a spans [0, 1].
    EXPECT_GT(table.counts.front(), 0u);
    EXPECT_GT(table.counts.back(), 0u);
  }
}

TEST(AnimAttributes, OneVisibleVoxelHasOneLevelAtAZero) {
  Volume volume({4, 4, 4}, VoxelType::kUint8);
  volume.setRawValue(volume.index(1, 2, 3), 200.0);
  const VoxelAttributes attributes = computeVoxelAttributes(volume, makeWindowMap(volume, 0, 255), cutLut(), {});
  ASSERT_EQ(attributes.voxels.size(), 1u);
  const LevelTable table = quantize(attributes, DelayAttribute::kIntensity, 256);
  EXPECT_EQ(table.levelCount(), 1);
  EXPECT_EQ(table.normalized(0), 0.0);
}

TEST(AnimAttributes, SelectionKeepsWhatANaiveTestKeeps) {
  const Fixture f;
  VoxelSelection selection;
  selection.sphere = VoxelSelection::Sphere{{4.0, 3.0, 2.0}, 5.0};
  selection.window = glm::dvec2(50.0, 220.0);
  const VoxelAttributes kept = computeVoxelAttributes(f.volume, f.window, f.lut, selection);
  std::vector<uint32_t> expected;
  for (const AnimatedVoxel& v : f.attributes.voxels) {
    const glm::dvec3 centre = glm::dvec3(v.grid) + 0.5;  // identity geometry
    const double raw = f.volume.rawValue(v.index);
    if (glm::distance(centre, glm::dvec3(4.0, 3.0, 2.0)) <= 2.5 && raw >= 50.0 && raw <= 220.0)
      expected.push_back(v.index);
  }
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(kept.voxels.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(kept.voxels[i].index, expected[i]);
  selection = {};
  selection.box = VoxelSelection::Box{{100, 100, 100}, {101, 101, 101}};
  EXPECT_TRUE(computeVoxelAttributes(f.volume, f.window, f.lut, selection).voxels.empty());
}

TEST(AnimHistogram, RanksAreOneBasedByIndexWithinTheBin) {
  const Fixture f;
  const Histogram1d h = histogram1d(f.attributes, DelayAttribute::kIntensity, 8);
  const auto& voxels = f.attributes.voxels;
  uint64_t largest = 0;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const int bin = std::min(int(voxels[i].intensity * 8), 7);
    EXPECT_EQ(h.binOfVoxel[i], uint32_t(bin));
    uint32_t rank = 1;  // animated voxels of the same bin with a smaller index, plus one
    for (std::size_t j = 0; j < voxels.size(); ++j) {
      if (voxels[j].index < voxels[i].index && std::min(int(voxels[j].intensity * 8), 7) == bin) ++rank;
    }
    EXPECT_EQ(h.rankOfVoxel[i], rank);
  }
  for (int b = 0; b < 8; ++b) {
    uint64_t count = 0;
    for (const AnimatedVoxel& v : voxels) count += std::min(int(v.intensity * 8), 7) == b;
    EXPECT_EQ(h.counts[b], count);
    largest = std::max(largest, count);
  }
  EXPECT_EQ(h.maxCount, largest);
}

TEST(AnimHistogram, TwoDimensionalCountsAndLogShade) {
  const Fixture f;
  const Histogram2d h = histogram2d(f.attributes, 4, 3);
  std::vector<uint64_t> naive(12, 0);
  for (const AnimatedVoxel& v : f.attributes.voxels) {
    const int i = std::min(int(v.intensity * 4), 3);
    const int g = std::min(int(v.gradient / f.attributes.gradientMax * 3), 2);
    ++naive[std::size_t(i + 4 * g)];
  }
  EXPECT_EQ(h.counts, naive);
  const uint64_t maxCount = *std::max_element(naive.begin(), naive.end());
  for (std::size_t b = 0; b < 12; ++b) {
    EXPECT_NEAR(h.logShade(b), std::log(1.0 + naive[b]) / std::log(1.0 + maxCount), 1e-15);
  }
}

TEST(AnimHistogram, BarHeightsFollowD2) {
  EXPECT_EQ(barHeight(1, 1, HistogramScale::kLog), 0.0);
  EXPECT_NEAR(barHeight(8, 64, HistogramScale::kLog), 0.5, 1e-15);  // ln 8 / ln 64
  EXPECT_EQ(barHeight(64, 64, HistogramScale::kLog), 1.0);
  EXPECT_EQ(barHeight(1, 4, HistogramScale::kLinear), 0.125);
  EXPECT_EQ(barHeight(4, 4, HistogramScale::kLinear), 0.875);
}

TEST(AnimRepresentation, PositionsLieInTheirFramesAndTheHistogramBesideTheVolume) {
  Fixture f;
  f.volume.spacing = {1.0, 1.0, 2.0};
  const Histogram2d joint = histogram2d(f.attributes, 16, 16);
  const std::vector<glm::dvec3> local =
      localPositions(Representation::kHistogram2d, {.attributes = &f.attributes, .joint = &joint});
  ASSERT_EQ(local.size(), f.attributes.voxels.size());
  for (std::size_t v = 0; v < local.size(); ++v) {
    const uint32_t bin = joint.binOfVoxel[v];
    EXPECT_EQ(local[v], glm::dvec3((bin % 16 + 0.5) / 16, (bin / 16 + 0.5) / 16, 0.0));
  }
  const glm::dmat4 placement = besideVolume(f.volume);
  // The volume spans world x in [0, 9], y in [0, 7], z in [0, 10]: a square of side 10 at x = 10 + 1.
  const glm::dvec3 corner0(placement * glm::dvec4(0, 0, 0, 1)), corner1(placement * glm::dvec4(1, 1, 0, 1));
  EXPECT_EQ(corner0, glm::dvec3(10.0, 0.0, 5.0));
  EXPECT_EQ(corner1, glm::dvec3(20.0, 10.0, 5.0));
  const std::vector<glm::dvec3> grid = localPositions(Representation::kVolume, {.attributes = &f.attributes});
  const glm::dvec3 world(volumePlacement(f.volume) * glm::dvec4(grid[0], 1.0));
  EXPECT_EQ(world, (glm::dvec3(f.attributes.voxels[0].grid) + 0.5) * glm::dvec3(1, 1, 2));
}

}  // namespace
}  // namespace voltra::anim
