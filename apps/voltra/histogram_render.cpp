#include "histogram_render.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "plot/linear_ticks.hpp"

namespace voltra::app {
namespace {

constexpr int kPixelsPerXTick = 56;  // room for a label such as "-1024.5"
constexpr int kPixelsPerYTick = 36;

std::vector<plot::AxisTick> rangeTicks(glm::dvec2 range, int pixels, int pixelsPerTick) {
  const plot::LinearTicks ticks = plot::linearTicks(range.x, range.y, std::max(2, pixels / pixelsPerTick));
  std::vector<plot::AxisTick> out;
  for (const double v : ticks.values) {
    const double fraction = range.y > range.x ? (v - range.x) / (range.y - range.x) : 0.0;
    out.push_back({std::clamp(fraction, 0.0, 1.0), plot::tickLabel(v, ticks.step)});
  }
  return out;
}

// Counts up the bars' axis, where a bar of count c ends (anim::chartBarHeight).
std::vector<plot::AxisTick> countTicks(uint64_t maxCount, HistogramScale scale, int pixels) {
  std::vector<plot::AxisTick> out{{0.0, "0"}};
  if (scale == HistogramScale::kLog) {
    for (double c = 1.0; c <= double(maxCount); c *= 10.0)
      out.push_back({anim::chartBarHeight(uint64_t(c), maxCount, scale), plot::tickLabel(c, 1.0)});
    return out;
  }
  const plot::LinearTicks ticks = plot::linearTicks(0.0, double(maxCount), std::max(2, pixels / kPixelsPerYTick));
  const double step = std::max(ticks.step, 1.0);
  for (double c = step; c <= double(maxCount); c += step)
    out.push_back({c / double(maxCount), plot::tickLabel(c, step)});
  return out;
}

plot::Color colourOf(glm::dvec3 c) { return {float(c.r), float(c.g), float(c.b), 1.0f}; }

}  // namespace

HistogramRender renderHistogram(const Scene& scene, const Volume& volume) {
  const std::optional<Representation> kind = scene.histogramImage();
  if (!kind) fail("renderHistogram: render_mode \"", nameOf(scene.renderMode), "\" is not a histogram");
  HistogramRender out;
  out.data = anim::histogramImageData(scene, volume, *kind);
  const anim::HistogramImageData& data = out.data;
  plot::HistogramChart& chart = out.chart;
  chart.width = scene.image.width;
  chart.height = scene.image.height;
  chart.columns = data.columns;
  chart.rows = data.rows;
  const char* intensityLabel = "intensity (raw value)";
  const char* gradientLabel = "gradient magnitude (raw units per world unit)";
  const std::string counts = concat(data.voxels, " voxels, fullest bin ", data.maxCount);
  if (*kind == Representation::kHistogram2d) {
    chart.title = "2D histogram: " + counts;
    chart.xLabel = intensityLabel;
    chart.yLabel = gradientLabel;
    chart.columnsKey = "animation.bins.intensity";
    chart.rowsKey = "animation.bins.gradient";
  } else {
    const bool intensity = *kind == Representation::kHistogramIntensity;
    chart.title = concat(intensity ? "intensity" : "gradient magnitude", " histogram: ", counts);
    chart.xLabel = intensity ? intensityLabel : gradientLabel;
    chart.yLabel = data.scale == HistogramScale::kLog ? "voxels (log scale)" : "voxels";
    chart.columnsKey = intensity ? "animation.bins.intensity" : "animation.bins.gradient";
    chart.barHeights = data.barHeights;
  }
  chart.occupied.resize(data.counts.size());
  chart.colours.resize(data.counts.size());
  for (std::size_t bin = 0; bin < data.counts.size(); ++bin) {
    chart.occupied[bin] = data.counts[bin] > 0;
    chart.colours[bin] = colourOf(data.colours[bin]);
  }
  // Ticks need the plot's size; the layout does not depend on them.
  out.layout = plot::layOutHistogram(chart);
  chart.xTicks = rangeTicks(data.xRange, out.layout.plotWidth, kPixelsPerXTick);
  chart.yTicks = data.rows > 1 ? rangeTicks(data.yRange, out.layout.plotHeight, kPixelsPerYTick)
                               : countTicks(data.maxCount, data.scale, out.layout.plotHeight);
  out.rgba = plot::drawHistogramChart(chart, out.layout);
  return out;
}

}  // namespace voltra::app
