// What the defaults read from the data, each against a brute-force count over the voxels
// of a volume made here: percentiles and Otsu's threshold, label maps, the extremes of
// columns, the box where samples contribute.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "volume/column_extrema.hpp"
#include "volume/contributing_bounds.hpp"
#include "volume/generate.hpp"
#include "volume/label_map.hpp"
#include "volume/value_histogram.hpp"

namespace voltra {
namespace {

// A uint16 volume of two noisy classes: `dark` voxels around 100 and the rest around 900.
Volume twoClasses(int dark, int total, std::mt19937& random) {
  Volume volume({total, 1, 1}, VoxelType::kUint16);
  std::normal_distribution<double> noise(0.0, 40.0);
  for (int i = 0; i < total; ++i) volume.setRawValue(std::size_t(i), (i < dark ? 100.0 : 900.0) + noise(random));
  return volume;
}

// Otsu's criterion by brute force: the split t (class 0: values <= t) of largest
// between-class variance w0 w1 (mu0 - mu1)^2 over the voxels themselves.
double bruteForceOtsu(const Volume& volume) {
  std::vector<double> values;
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) values.push_back(volume.rawValue(i));
  std::sort(values.begin(), values.end());
  double best = -1.0, threshold = 0.0;
  for (std::size_t k = 0; k + 1 < values.size(); ++k) {
    if (values[k] == values[k + 1]) continue;
    double mean0 = 0.0, mean1 = 0.0;
    for (std::size_t i = 0; i <= k; ++i) mean0 += values[i];
    for (std::size_t i = k + 1; i < values.size(); ++i) mean1 += values[i];
    const double w0 = double(k + 1), w1 = double(values.size() - k - 1);
    mean0 /= w0;
    mean1 /= w1;
    const double variance = w0 * w1 * (mean0 - mean1) * (mean0 - mean1);
    if (variance > best) {
      best = variance;
      threshold = 0.5 * (values[k] + values[k + 1]);
    }
  }
  return threshold;
}

TEST(ValueHistogram, OtsuSplitsTwoClassesWhereBruteForceDoes) {
  std::mt19937 random(7);
  for (int dark : {300, 1000, 1700}) {
    const Volume volume = twoClasses(dark, 2000, random);
    const ValueHistogram histogram(volume);
    const ValueRange range = volume.range();
    const double threshold = histogram.otsuThreshold(range.min, range.max);
    EXPECT_DOUBLE_EQ(threshold, bruteForceOtsu(volume)) << dark << " dark voxels";
    EXPECT_GT(threshold, 200.0);
    EXPECT_LT(threshold, 800.0);
  }
}

TEST(ValueHistogram, PercentilesCountTheVoxels) {
  std::mt19937 random(3);
  const Volume volume = twoClasses(500, 2000, random);
  std::vector<double> sorted;
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) sorted.push_back(volume.rawValue(i));
  std::sort(sorted.begin(), sorted.end());
  const ValueHistogram histogram(volume);
  for (double fraction : {0.005, 0.25, 0.5, 0.995}) {
    // Exact bins: the smallest value that at least `fraction` of the voxels do not exceed.
    const std::size_t rank = std::size_t(std::ceil(fraction * double(sorted.size()))) - 1;
    EXPECT_EQ(histogram.percentile(fraction), sorted[rank]) << fraction;
  }
}

// Three labels in a background of 0: nested boxes and a separate ball.
Volume threeLabels(VoxelType type) {
  Volume volume({40, 32, 24}, type);
  for (int z = 0; z < 24; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 40; ++x) {
        int label = 0;
        if (x >= 4 && x < 20 && y >= 4 && y < 28 && z >= 4 && z < 20) label = 1;
        if (x >= 8 && x < 16 && y >= 10 && y < 22 && z >= 8 && z < 16) label = 2;
        if (glm::length(glm::dvec3(x, y, z) - glm::dvec3(30, 16, 12)) < 7.0) label = 3;
        volume.setRawValue(volume.index(x, y, z), label);
      }
  return volume;
}

TEST(LabelMap, FewIntegerValuesInRegionsAreLabels) {
  for (VoxelType type : {VoxelType::kUint8, VoxelType::kInt16, VoxelType::kFloat32}) {
    const std::optional<LabelStatistics> statistics = labelStatistics(threeLabels(type));
    ASSERT_TRUE(statistics.has_value());
    EXPECT_EQ(statistics->values, (std::vector<double>{0, 1, 2, 3}));
    EXPECT_TRUE(isLabelMap(*statistics)) << statistics->changeFraction;
  }
}

TEST(LabelMap, MeasurementsAreNotLabels) {
  // 8-bit data with few values: a smooth ball (every neighbour a new value) ...
  const std::optional<LabelStatistics> ball =
      labelStatistics(generateVolume("sphere", {32, 32, 32}, 1.0, VoxelType::kUint8));
  ASSERT_TRUE(ball.has_value());
  EXPECT_FALSE(ball->values.empty());
  EXPECT_FALSE(isLabelMap(*ball)) << ball->changeFraction;
  // ... an 8-bit ramp of 64 values ...
  const std::optional<LabelStatistics> ramp =
      labelStatistics(generateVolume("ramp", {64, 8, 8}, 1.0, VoxelType::kUint8));
  EXPECT_FALSE(isLabelMap(*ramp)) << ramp->changeFraction;
  // ... noisy regions (an 8-bit scan of the three labels' shapes) ...
  Volume noisy = threeLabels(VoxelType::kUint8);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> noise(-3, 3);
  for (std::size_t i = 0; i < noisy.voxelCount(); ++i) {
    if (noisy.rawValue(i) != 0.0) noisy.setRawValue(i, 60.0 * noisy.rawValue(i) + noise(random));
  }
  const std::optional<LabelStatistics> scan = labelStatistics(noisy);
  EXPECT_FALSE(isLabelMap(*scan)) << scan->changeFraction;
  // ... and float values that are not integers, which are not counted at all.
  Volume fractions = threeLabels(VoxelType::kFloat32);
  fractions.setRawValue(5, 0.5);
  EXPECT_TRUE(labelStatistics(fractions)->values.empty());
  // One value is a constant, not a label map.
  EXPECT_FALSE(isLabelMap(*labelStatistics(generateVolume("constant", {8, 8, 8}, 0.0, VoxelType::kUint8))));
}

TEST(LabelMap, MoreThanTheLimitOfValuesIsNotCounted) {
  Volume many({int(kMaxLabelValues) + 1, 4, 4}, VoxelType::kUint16);
  for (std::size_t i = 0; i < many.voxelCount(); ++i) many.setRawValue(i, double(i % (kMaxLabelValues + 1)));
  EXPECT_TRUE(labelStatistics(many)->values.empty());
  Volume limit({int(kMaxLabelValues), 4, 4}, VoxelType::kUint16);
  for (std::size_t i = 0; i < limit.voxelCount(); ++i) limit.setRawValue(i, double(i % kMaxLabelValues));
  EXPECT_EQ(labelStatistics(limit)->values.size(), kMaxLabelValues);
}

TEST(ColumnExtrema, PercentilesOfTheColumnsMaximaAndMinima) {
  Volume volume({9, 7, 5}, VoxelType::kFloat32);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) volume.setRawValue(i, uniform(random));
  const glm::ivec3 dims = volume.dims();
  for (int axis = 0; axis < 3; ++axis) {
    for (ColumnExtreme extreme : {ColumnExtreme::kMaximum, ColumnExtreme::kMinimum}) {
      const bool maxima = extreme == ColumnExtreme::kMaximum;
      const double threshold = maxima ? 0.3 : 0.7;
      // Brute force: walk each column along `axis`.
      std::vector<double> columns;
      const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
      for (int b = 0; b < dims[v]; ++b)
        for (int a = 0; a < dims[u]; ++a) {
          double best = maxima ? -1.0 : 2.0;
          for (int t = 0; t < dims[axis]; ++t) {
            glm::ivec3 p;
            p[u] = a;
            p[v] = b;
            p[axis] = t;
            const double value = volume.rawValueAt(p);
            best = maxima ? std::max(best, value) : std::min(best, value);
          }
          if (maxima ? best > threshold : best < threshold) columns.push_back(best);
        }
      std::sort(columns.begin(), columns.end());
      const double fraction = 0.9;
      const std::size_t rank = std::size_t(std::lround((maxima ? fraction : 1.0 - fraction) * (columns.size() - 1)));
      EXPECT_EQ(columnExtremePercentile(volume, axis, extreme, threshold, fraction), columns[rank])
          << "axis " << axis << (maxima ? " maxima" : " minima");
    }
  }
  EXPECT_FALSE(columnExtremePercentile(volume, 2, ColumnExtreme::kMaximum, 2.0, 0.5).has_value());
}

TEST(ContributingRegion, IsTheBoxOfTheVoxelsThatShowAndTheCellsThatHoldThem) {
  // A ball of radius 5 voxels centred at (20, 44, 30) in a 64^3 box of zeros, under the
  // grey ramp over [0, 1]: the box holds every voxel above 0 and lies within a voxel of them.
  Volume volume({64, 64, 64}, VoxelType::kFloat32);
  glm::dvec3 lo(1e9), hi(-1e9);
  std::vector<glm::dvec3> shown;
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const glm::dvec3 centre = glm::dvec3(x, y, z) + 0.5;
        const double value = std::max(0.0, 1.0 - glm::length(centre - glm::dvec3(20, 44, 30)) / 5.0);
        volume.setRawValue(volume.index(x, y, z), value);
        if (value > 0.0) {
          lo = glm::min(lo, glm::dvec3(x, y, z));
          hi = glm::max(hi, glm::dvec3(x, y, z) + 1.0);
          shown.push_back(centre);
        }
      }
  const TransferLut lut = bakeTransferLut(TransferFunction::ramp(), 4096, 0.5);
  const SkipCriteria criteria{.rule = SkipRule::kTransparent, .lut = &lut, .window = makeWindowMap(volume, 0.0, 1.0)};
  const std::optional<ContributingRegion> region = contributingRegion(volume, criteria);
  ASSERT_TRUE(region.has_value());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(region->bounds.lo[i], lo[i]) << i;
    EXPECT_GE(region->bounds.hi[i], hi[i]) << i;
    EXPECT_GE(region->bounds.lo[i], lo[i] - 1.0) << i;
    EXPECT_LE(region->bounds.hi[i], hi[i] + 1.0) << i;
  }
  // The cells lie in the box and hold every voxel that shows; with the voxel around each
  // cell that its samples read, the ball's 10-voxel box meets 3 x 3 x 3 cells of 8^3 at most.
  EXPECT_GE(region->cells.size(), 1u);
  EXPECT_LE(region->cells.size(), 27u);
  for (const glm::dvec3& p : shown) {
    const bool held = std::any_of(region->cells.begin(), region->cells.end(), [&](const IndexBounds& cell) {
      return glm::all(glm::greaterThanEqual(p, cell.lo)) && glm::all(glm::lessThanEqual(p, cell.hi));
    });
    ASSERT_TRUE(held) << p.x << " " << p.y << " " << p.z;
  }
  for (const IndexBounds& cell : region->cells) {
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(cell.lo, region->bounds.lo)));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(cell.hi, region->bounds.hi)));
  }
  // A transfer function that shows nothing has nothing to frame; one that skips nothing, all.
  const TransferLut clear = bakeTransferLut(TransferFunction({{0.0, glm::dvec4(0.0)}, {1.0, glm::dvec4(0.0)}}), 64, 1);
  EXPECT_FALSE(contributingRegion(volume, {.rule = SkipRule::kTransparent, .lut = &clear}).has_value());
  const std::optional<ContributingRegion> all = contributingRegion(volume, {.rule = SkipRule::kNever, .lut = &clear});
  EXPECT_EQ(all->bounds.hi, glm::dvec3(64.0));
}

}  // namespace
}  // namespace voltra
