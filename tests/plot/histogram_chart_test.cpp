// The histogram render modes' charts (histogram_render.hpp) against histograms counted here
// from the animated voxels: at a whole number of pixels per bin, the occupied cells and bars
// are exactly the non-empty bins, in the colour docs/transitions.md defines; axes in raw
// units; labels in the margins; and the refusals (nothing shown, bins that do not fit).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "anim/voxel_attributes.hpp"
#include "core/error.hpp"
#include "histogram_render.hpp"
#include "plot/linear_ticks.hpp"
#include "scene/scene_json.hpp"

namespace voltra::app {
namespace {

using nlohmann::json;

Volume randomVolume(glm::ivec3 dims) {
  Volume volume(dims, VoxelType::kUint8);
  std::mt19937 random(5);
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) volume.setRawValue(i, double(random() % 256));
  volume.spacing = {1.0, 2.0, 0.5};
  return volume;
}

// Hidden below windowed 0.3, coloured above.
const json kCutTransfer = json::parse(
    R"({"points": [[0, 0, 0, 0, 0], [0.3, 0, 0, 0, 0], [0.31, 0.9, 0.2, 0.1, 0.5], [1, 0.2, 0.4, 1.0, 0.8]]})");

Scene sceneFor(const Volume& volume, json patch) {
  json document = {{"volume", {{"generate", "sphere"}, {"size", {volume.dims().x, volume.dims().y, volume.dims().z}}}},
                   {"window", {10, 240}},
                   {"transfer_function", kCutTransfer}};
  document.merge_patch(patch);
  Scene scene = parseScene(document, ".");
  resolveDefaults(scene, volume);
  return scene;
}

// The animated voxels by the one visibility rule, as the transition uses them.
anim::VoxelAttributes attributesOf(const Scene& scene, const Volume& volume) {
  return anim::computeVoxelAttributes(volume, makeWindowMap(volume, scene.window->x, scene.window->y),
                                      bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0), {});
}

int binOf(double unit, int bins) { return std::min(int(std::floor(unit * bins)), bins - 1); }

// docs/transitions.md: the transfer colour's hue and saturation, HSV value 0.15 + 0.85 shade.
glm::dvec3 expectedColour(const Scene& scene, double windowed, uint64_t count, uint64_t maxCount) {
  const glm::dvec3 c(scene.transferFunction.evaluate(windowed));
  const double value = std::max({c.r, c.g, c.b});
  const double shade = std::log(1.0 + double(count)) / std::log(1.0 + double(maxCount));
  return (value > 0.0 ? c / value : glm::dvec3(1.0)) * (0.15 + 0.85 * shade);
}

const float* pixel(const HistogramRender& render, int x, int y) {
  return &render.rgba[(std::size_t(y) * render.layout.width + x) * 4];
}
bool black(const float* p) { return p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f; }
bool white(const float* p) { return p[0] == 1.0f && p[1] == 1.0f && p[2] == 1.0f; }

TEST(HistogramChart, TwoDimensionalCellsAreTheNonEmptyBinsInTheirColours) {
  const Volume volume = randomVolume({16, 16, 16});
  // 4 x 5 pixels per bin: 32 intensity bins across, 24 gradient bins up.
  const Scene scene = sceneFor(volume, {{"render_mode", "histogram2d"},
                                        {"animation", {{"bins", {{"intensity", 32}, {"gradient", 24}}}}},
                                        {"image", {{"width", 88 + 24 + 32 * 4}, {"height", 40 + 64 + 24 * 5}}}});
  const anim::VoxelAttributes attributes = attributesOf(scene, volume);
  ASSERT_GT(attributes.voxels.size(), 1000u);
  ASSERT_LT(attributes.voxels.size(), volume.voxelCount());
  std::vector<uint64_t> counts(32 * 24, 0);
  for (const anim::AnimatedVoxel& v : attributes.voxels)
    ++counts[binOf(v.intensity, 32) + 32 * binOf(v.gradient / attributes.gradientMax, 24)];
  const uint64_t maxCount = *std::max_element(counts.begin(), counts.end());

  const HistogramRender render = renderHistogram(scene, volume);
  const plot::HistogramLayout& l = render.layout;
  ASSERT_EQ(l.plotWidth, 128);
  ASSERT_EQ(l.plotHeight, 120);
  int occupied = 0;
  for (int g = 0; g < 24; ++g) {
    for (int i = 0; i < 32; ++i) {
      const uint64_t count = counts[i + 32 * g];
      const glm::dvec3 colour = expectedColour(scene, (i + 0.5) / 32, count, maxCount);
      occupied += count > 0;
      for (int dy = 0; dy < 5; ++dy) {
        for (int dx = 0; dx < 4; ++dx) {
          const float* p = pixel(render, l.plotX + 4 * i + dx, l.plotBottom() - 5 * (g + 1) + dy);
          ASSERT_EQ(!black(p), count > 0) << "bin " << i << ", " << g << " holds " << count;
          if (count == 0) continue;
          for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[k], colour[k], 1e-6) << "bin " << i << ", " << g;
        }
      }
    }
  }
  EXPECT_GT(occupied, 50);
  EXPECT_LT(occupied, 32 * 24);
  // The frame lies on the pixels around the plot, not on it.
  EXPECT_FALSE(white(pixel(render, l.plotX - 1, l.plotY + 10)));
  EXPECT_FALSE(white(pixel(render, l.plotX + 10, l.plotBottom())));
  EXPECT_TRUE(white(pixel(render, l.plotX - 3, l.plotY + 3)));
}

// 3 pixels per bin, and 188 pixels for 64 bins: 2 or 3 each, floor(b * 188 / 64) from the edge.
TEST(HistogramChart, BarsRiseToTheirCountsOnEitherScaleAndEveryNonEmptyBinShows) {
  const Volume volume = randomVolume({16, 16, 8});
  for (const auto& [scale, plotWidth] : {std::pair{"linear", 192}, {"log", 192}, {"log", 188}}) {
    SCOPED_TRACE(std::string(scale) + ", " + std::to_string(plotWidth));
    const Scene scene = sceneFor(volume, {{"render_mode", "histogram_intensity"},
                                          {"animation", {{"bins", {{"intensity", 64}}}, {"histogram_scale", scale}}},
                                          {"image", {{"width", 88 + 24 + plotWidth}, {"height", 300}}}});
    const anim::VoxelAttributes attributes = attributesOf(scene, volume);
    std::vector<uint64_t> counts(64, 0);
    for (const anim::AnimatedVoxel& v : attributes.voxels) ++counts[binOf(v.intensity, 64)];
    const uint64_t maxCount = *std::max_element(counts.begin(), counts.end());
    const HistogramRender render = renderHistogram(scene, volume);
    const plot::HistogramLayout& l = render.layout;
    ASSERT_EQ(l.plotWidth, plotWidth);
    for (int b = 0; b < 64; ++b) {
      const double h = std::string(scale) == "linear"
                           ? double(counts[b]) / double(maxCount)
                           : std::log(1.0 + double(counts[b])) / std::log(1.0 + double(maxCount));
      const int expected = counts[b] == 0 ? 0 : std::max(1, int(std::lround(h * l.plotHeight)));
      for (int x = l.plotX + b * plotWidth / 64; x < l.plotX + (b + 1) * plotWidth / 64; ++x) {
        int lit = 0;
        for (int y = l.plotY; y < l.plotBottom(); ++y) {
          const bool bar = !black(pixel(render, x, y));
          EXPECT_EQ(bar, y >= l.plotBottom() - expected) << "bin " << b << " row " << y;
          lit += bar;
        }
        EXPECT_EQ(lit, expected) << "bin " << b << " holds " << counts[b];
      }
    }
    // The fewest-voxel non-empty bins still show: the random data leaves none empty here.
    EXPECT_EQ(std::count(counts.begin() + 20, counts.end(), 0u), 0);
  }
}

// raw = 3x on a grid of spacing 0.5 along x: 6 raw units per world unit inside, 3 at the
// two faces (clamped neighbours); the gradient axis spans [0, 6]. The transfer function
// hides x = 0, so the faces' bin holds x = 7 alone.
TEST(HistogramChart, GradientAxesAreInRawUnitsPerWorldUnitAndBinsTakeTheirVoxelsMeanColour) {
  Volume volume(glm::ivec3(8, 4, 4), VoxelType::kFloat32);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 8; ++x) volume.setRawValue(volume.index(x, y, z), 3.0 * x);
  volume.spacing = {0.5, 1.0, 1.0};
  const json shown = json::parse(R"({"points": [[0, 1, 0, 0, 0], [0.01, 1, 0, 0, 0.5], [1, 0, 0, 1, 0.5]]})");
  const json bins = {{"gradient", 4}, {"intensity", 8}};
  const json image = {{"width", 400}, {"height", 300}};
  const Scene gradient = sceneFor(volume, {{"render_mode", "histogram_gradient"},
                                           {"window", {0, 100}},
                                           {"transfer_function", shown},
                                           {"animation", {{"bins", bins}}},
                                           {"image", image}});
  const HistogramRender render = renderHistogram(gradient, volume);
  EXPECT_NEAR(render.data.xRange.x, 0.0, 1e-12);
  EXPECT_NEAR(render.data.xRange.y, 6.0, 1e-12);
  // 3 of 6 is bin 2 of 4 (the face x = 7), 6 of 6 the last bin (x = 1 to 6).
  EXPECT_EQ(render.data.counts, (std::vector<uint64_t>{0, 0, 16, 96}));
  const glm::dvec3 faces = expectedColour(gradient, 0.21, 16, 96);
  const glm::dvec3 inside = expectedColour(gradient, (0.03 + 0.06 + 0.09 + 0.12 + 0.15 + 0.18) / 6.0, 96, 96);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(render.data.colours[2][k], faces[k], 1e-12);
    EXPECT_NEAR(render.data.colours[3][k], inside[k], 1e-12);
  }
  const Scene twoD = sceneFor(volume, {{"render_mode", "histogram2d"},
                                       {"window", {0, 100}},
                                       {"transfer_function", shown},
                                       {"animation", {{"bins", bins}}},
                                       {"image", image}});
  const HistogramRender chart2d = renderHistogram(twoD, volume);
  EXPECT_NEAR(chart2d.data.xRange.y, 100.0, 1e-12);
  EXPECT_NEAR(chart2d.data.yRange.y, 6.0, 1e-12);
  EXPECT_EQ(chart2d.chart.yTicks.back().label, "6");
  EXPECT_EQ(chart2d.chart.xTicks.back().label, "100");
}

TEST(HistogramChart, AxisLabelsAndTheTitleAreDrawnInTheMargins) {
  const Volume volume = randomVolume({8, 8, 8});
  for (const char* mode : {"histogram2d", "histogram_intensity", "histogram_gradient"}) {
    SCOPED_TRACE(mode);
    const HistogramRender render = renderHistogram(
        sceneFor(volume, {{"render_mode", mode}, {"image", {{"width", 480}, {"height", 400}}}}), volume);
    const plot::HistogramLayout& l = render.layout;
    const auto inked = [&](int x0, int y0, int x1, int y1) {
      int count = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) count += !white(pixel(render, x, y));
      return count;
    };
    // Left of the ticks: the y tick labels and the y label; below the ticks: the x tick
    // labels and the x label; above the plot: the title.
    EXPECT_GT(inked(0, l.plotY, l.plotX - 8, l.plotBottom()), 100);
    EXPECT_GT(inked(0, 0, 30, l.height), 50) << "the rotated y label";
    EXPECT_GT(inked(l.plotX, l.plotBottom() + 8, l.plotX + l.plotWidth, l.height), 200);
    EXPECT_GT(inked(l.plotX, l.plotBottom() + 30, l.plotX + l.plotWidth, l.height), 50) << "the x label";
    EXPECT_GT(inked(0, 0, l.width, l.plotY - 2), 100) << "the title";
    EXPECT_GE(render.chart.xTicks.size(), 3u);
    EXPECT_GE(render.chart.yTicks.size(), 2u);
  }
}

TEST(HistogramChart, NothingShownOrSelectedIsAnErrorSayingWhy) {
  const Volume volume = randomVolume({8, 8, 8});
  const json invisible = json::parse(R"({"points": [[0, 1, 1, 1, 0], [1, 1, 1, 1, 0]]})");
  try {
    renderHistogram(sceneFor(volume, {{"render_mode", "histogram2d"}, {"transfer_function", invisible}}), volume);
    FAIL() << "an empty histogram was drawn";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(),
                 "render_mode \"histogram2d\": the histogram is empty: the transfer function shows no voxel (its "
                 "opacity is 0 at every voxel's value)");
  }
  try {
    renderHistogram(sceneFor(volume, {{"render_mode", "histogram_intensity"},
                                      {"animation", {{"select", {{"window", {1000, 2000}}}}}}}),
                    volume);
    FAIL() << "an empty selection was drawn";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("no voxel the transfer function shows lies in animation.select"),
              std::string::npos)
        << error.what();
  }
}

TEST(HistogramChart, BinsThatDoNotFitAPixelEachAreAnErrorNamingTheKeys) {
  const Volume volume = randomVolume({8, 8, 8});
  try {
    renderHistogram(sceneFor(volume, {{"render_mode", "histogram2d"}, {"image", {{"width", 300}, {"height", 400}}}}),
                    volume);
    FAIL() << "256 bins drawn into 188 pixels";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(),
                 "a histogram of 256 bins across (animation.bins.intensity) needs an image at least 368 pixels wide "
                 "(image.width is 300)");
  }
  EXPECT_THROW(
      renderHistogram(sceneFor(volume, {{"render_mode", "histogram2d"}, {"image", {{"width", 400}, {"height", 300}}}}),
                      volume),
      Error);
}

TEST(LinearTicks, StepsOfOneTwoOrFiveTimesAPowerOfTen) {
  const plot::LinearTicks unit = plot::linearTicks(0.0, 1.0, 6);
  EXPECT_DOUBLE_EQ(unit.step, 0.2);
  ASSERT_EQ(unit.values.size(), 6u);
  EXPECT_EQ(plot::tickLabel(unit.values[1], unit.step), "0.2");
  EXPECT_EQ(plot::tickLabel(unit.values[5], unit.step), "1.0");
  const plot::LinearTicks hu = plot::linearTicks(-1024.0, 3071.0, 6);
  EXPECT_DOUBLE_EQ(hu.step, 1000.0);
  EXPECT_EQ(hu.values, (std::vector<double>{-1000.0, 0.0, 1000.0, 2000.0, 3000.0}));
  EXPECT_EQ(plot::tickLabel(hu.values[0], hu.step), "-1000");
  EXPECT_EQ(plot::linearTicks(5.0, 5.0, 4).values, std::vector<double>{5.0});
  EXPECT_EQ(plot::tickLabel(-1e-17, 0.5), "0.0");
}

}  // namespace
}  // namespace voltra::app
