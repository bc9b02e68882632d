#include "anim/histogram_image.hpp"

#include <algorithm>
#include <cmath>

#include "anim/histogram.hpp"
#include "anim/voxel_attributes.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

constexpr double kDarkest = 0.15;  // the HSV value of a bin's colour at shade 0

// The transfer function's colour at windowed value w (exact, not the baked table).
glm::dvec3 transferColour(const TransferFunction& function, double w) { return glm::dvec3(function.evaluate(w)); }

}  // namespace

glm::dvec3 binColour(glm::dvec3 colour, double shade) {
  const double value = std::max({colour.r, colour.g, colour.b});
  const glm::dvec3 hue = value > 0.0 ? colour / value : glm::dvec3(1.0);
  return hue * (kDarkest + (1.0 - kDarkest) * std::clamp(shade, 0.0, 1.0));
}

double chartBarHeight(uint64_t count, uint64_t maxCount, HistogramScale scale) {
  if (count == 0 || maxCount == 0) return 0.0;
  if (scale == HistogramScale::kLinear) return double(count) / double(maxCount);
  return std::log1p(double(count)) / std::log1p(double(maxCount));
}

HistogramImageData histogramImageData(const Scene& scene, const Volume& volume, Representation kind) {
  if (kind == Representation::kVolume) fail("histogramImageData: the volume is not a histogram");
  const AnimationSettings animation = scene.animation.value_or(AnimationSettings{});
  const glm::dvec2 window = *scene.window;
  const WindowMap windowMap = makeWindowMap(volume, window.x, window.y);
  const TransferLut splatLut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
  const VoxelAttributes attributes = computeVoxelAttributes(volume, windowMap, splatLut, animation.select);
  if (attributes.voxels.empty()) {
    fail("render_mode \"", nameOf(kind), "\": the histogram is empty: ",
         animation.select.empty() ? "the transfer function shows no voxel (its opacity is 0 at every voxel's value)"
                                  : "no voxel the transfer function shows lies in animation.select");
  }
  HistogramImageData data;
  data.kind = kind;
  data.voxels = attributes.voxels.size();
  data.scale = animation.histogramScale;
  // Windowed units per world unit -> raw units per world unit: windowed = (raw - lo) / (hi - lo).
  const double gradientMax = attributes.gradientMax * (window.y - window.x);

  if (kind == Representation::kHistogram2d) {
    const Histogram2d histogram = histogram2d(attributes, animation.intensityBins, animation.gradientBins);
    data.columns = histogram.intensityBins;
    data.rows = histogram.gradientBins;
    data.counts = histogram.counts;
    data.maxCount = histogram.maxCount;
    data.xRange = window;
    data.yRange = {0.0, gradientMax};
    data.colours.resize(data.counts.size());
    for (std::size_t bin = 0; bin < data.counts.size(); ++bin) {
      const double centre = (double(bin % std::size_t(data.columns)) + 0.5) / data.columns;
      data.colours[bin] = binColour(transferColour(scene.transferFunction, centre), histogram.logShade(bin));
    }
    return data;
  }

  const bool intensity = kind == Representation::kHistogramIntensity;
  const Histogram1d histogram =
      histogram1d(attributes, intensity ? DelayAttribute::kIntensity : DelayAttribute::kGradient,
                  intensity ? animation.intensityBins : animation.gradientBins);
  data.columns = histogram.bins;
  data.counts = histogram.counts;
  data.maxCount = histogram.maxCount;
  data.xRange = intensity ? window : glm::dvec2(0.0, gradientMax);
  // A gradient bin's colour is the transfer function's at the mean windowed intensity of
  // its voxels; an intensity bin's at its centre.
  std::vector<double> intensitySum(data.counts.size(), 0.0);
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v)
    intensitySum[histogram.binOfVoxel[v]] += attributes.voxels[v].intensity;
  data.colours.resize(data.counts.size());
  data.barHeights.resize(data.counts.size());
  for (std::size_t bin = 0; bin < data.counts.size(); ++bin) {
    const uint64_t count = data.counts[bin];
    const double at = intensity   ? (double(bin) + 0.5) / data.columns
                      : count > 0 ? intensitySum[bin] / double(count)
                                  : 0.0;
    const double shade = std::log1p(double(count)) / std::log1p(double(data.maxCount));
    data.colours[bin] = binColour(transferColour(scene.transferFunction, at), shade);
    data.barHeights[bin] = chartBarHeight(count, data.maxCount, data.scale);
  }
  return data;
}

}  // namespace voltra::anim
