// The neighbourhood of trajectories.select against filters written here over the animated
// voxels' attributes: histogram rectangles and discs in normalized coordinates (u, v) =
// (windowed intensity, m / m_max), combined with the volume's sphere, and its bins.
#include <random>

#include <gtest/gtest.h>

#include "anim/histogram.hpp"
#include "anim/neighbourhood.hpp"
#include "anim/voxel_attributes.hpp"
#include "volume/opacity.hpp"

namespace voltra::anim {
namespace {

struct Fixture {
  Volume volume{glm::ivec3(11, 9, 7), VoxelType::kUint8};
  WindowMap window;
  TransferLut lut = bakeTransferLut(
      TransferFunction({{0.0, {0, 0, 0, 0}}, {0.2, {0, 0, 0, 0}}, {0.21, {1, 1, 1, 0.5}}, {1.0, {1, 1, 1, 0.5}}}), 256,
      1.0);
  VoxelAttributes attributes;
  Fixture() {
    std::mt19937 random(11);
    for (std::size_t i = 0; i < volume.voxelCount(); ++i) volume.setRawValue(i, double(random() % 256));
    volume.spacing = {1.0, 0.5, 2.0};
    window = makeWindowMap(volume, 5.0, 250.0);
    attributes = computeVoxelAttributes(volume, window, lut, {});
  }
};

TEST(Neighbourhood, HistogramRegionsHoldTheVoxelsAFilterHolds) {
  const Fixture f;
  ASSERT_GT(f.attributes.voxels.size(), 300u);
  ASSERT_GT(f.attributes.gradientMax, 0.0);
  const std::vector<HistogramRegion> regions = {
      HistogramRectangle{{0.3, 0.1}, {0.7, 0.6}}, HistogramRectangle{{0.0, 0.0}, {1.0, 1.0}},
      HistogramRectangle{{0.5, 0.5}, {0.5, 0.5}}, HistogramDisc{{0.5, 0.4}, 0.25}, HistogramDisc{{1.2, 1.2}, 0.1}};
  for (std::size_t r = 0; r < regions.size(); ++r) {
    std::size_t held = 0, expected = 0;
    for (const AnimatedVoxel& voxel : f.attributes.voxels) {
      const double u = voxel.intensity, v = voxel.gradient / f.attributes.gradientMax;
      bool inside = false;
      if (const auto* rectangle = std::get_if<HistogramRectangle>(&regions[r])) {
        inside = u >= rectangle->min.x && u <= rectangle->max.x && v >= rectangle->min.y && v <= rectangle->max.y;
      } else {
        const HistogramDisc& disc = std::get<HistogramDisc>(regions[r]);
        inside = (u - disc.centre.x) * (u - disc.centre.x) + (v - disc.centre.y) * (v - disc.centre.y) <=
                 disc.radius * disc.radius;
      }
      VoxelSelection selection;
      selection.histogram = regions[r];
      const bool got = inNeighbourhood(f.volume, selection, voxel, f.attributes.gradientMax);
      EXPECT_EQ(got, inside) << r << " voxel " << voxel.index;
      held += got;
      expected += inside;
    }
    if (r == 1) {
      EXPECT_EQ(held, f.attributes.voxels.size());
    }
    if (r == 0 || r == 3) {
      EXPECT_GT(expected, 10u) << r;
    }
    if (r == 4) {
      EXPECT_EQ(held, 0u);
    }
  }
}

TEST(Neighbourhood, BinCountsAreTheNeighbourhoodsVoxelsPerBin) {
  const Fixture f;
  const Histogram2d histogram = histogram2d(f.attributes, 16, 8);
  VoxelSelection all;
  EXPECT_EQ(neighbourhoodCounts(f.volume, all, f.attributes, histogram), histogram.counts);
  // A disc in the histogram and a sphere in the volume together: both must hold.
  VoxelSelection both;
  both.histogram = HistogramDisc{{0.6, 0.3}, 0.3};
  both.sphere = VoxelSelection::Sphere{{5.0, 2.0, 7.0}, 8.0};
  std::vector<uint64_t> expected(histogram.counts.size(), 0);
  for (std::size_t v = 0; v < f.attributes.voxels.size(); ++v) {
    const AnimatedVoxel& voxel = f.attributes.voxels[v];
    const glm::dvec2 p(voxel.intensity, voxel.gradient / f.attributes.gradientMax);
    const glm::dvec3 centre = (glm::dvec3(voxel.grid) + 0.5) * f.volume.spacing;  // origin 0, axis-aligned
    if (glm::length(p - glm::dvec2(0.6, 0.3)) > 0.3 || glm::length(centre - glm::dvec3(5, 2, 7)) > 4.0) continue;
    const int i = std::min(int(voxel.intensity * 16), 15);
    const int g = std::min(int(p.y * 8), 7);
    ++expected[std::size_t(i + 16 * g)];
  }
  const std::vector<uint64_t> counts = neighbourhoodCounts(f.volume, both, f.attributes, histogram);
  EXPECT_EQ(counts, expected);
  uint64_t total = 0;
  for (const uint64_t c : counts) total += c;
  EXPECT_GT(total, 3u);
  for (std::size_t b = 0; b < counts.size(); ++b) EXPECT_LE(counts[b], histogram.counts[b]) << b;
}

TEST(Neighbourhood, AConstantGradientPutsEveryVoxelOnTheLowestRow) {
  AnimatedVoxel voxel;
  voxel.intensity = 0.25;
  voxel.gradient = 0.0;
  EXPECT_EQ(histogramCoordinates(voxel, 0.0), glm::dvec2(0.25, 0.0));
  EXPECT_TRUE(inHistogramRegion(HistogramRectangle{{0.25, 0.0}, {0.25, 0.0}}, {0.25, 0.0}));  // borders held
  EXPECT_FALSE(inHistogramRegion(HistogramDisc{{0.0, 0.0}, 0.2}, {0.25, 0.0}));
}

}  // namespace
}  // namespace voltra::anim
