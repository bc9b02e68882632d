// A histogram chart as data, its layout and its drawing: bins as cells (2D) or bars (1D)
// on a black plot, whole pixels per bin so that every pixel of the plot belongs to exactly
// one bin, ticks and labels drawn with cairo on white. The bins' pixels are written in
// float as given, so an EXR holds their colours exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plot/log_chart.hpp"

namespace voltra::plot {

struct AxisTick {
  double fraction = 0.0;  // along the axis, 0 at its low end (left, bottom) and 1 at its high end
  std::string label;
};

struct HistogramChart {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  int columns = 0;  // bins across
  int rows = 1;     // bins up for a 2D histogram (cells); 1: a 1D histogram (bars)
  // For error messages: what sets the columns and rows (e.g. "animation.bins.intensity").
  std::string columnsKey;
  std::string rowsKey;
  std::vector<bool> occupied;      // per bin, column fastest, row 0 at the bottom
  std::vector<Color> colours;      // per bin, straight RGB (alpha ignored)
  std::vector<double> barHeights;  // 1D: per column, in [0, 1] of the plot's height
  std::vector<AxisTick> xTicks;
  std::vector<AxisTick> yTicks;
  int width = 512;
  int height = 512;
};

// Pixel coordinates, y down. The plot is the image less its margins; bin column c covers
// x in [binLeft(c), binLeft(c + 1)), and a 2D chart's bin row r (0 at the bottom) covers y in
// [binTop(r), binTop(r - 1)): floor(c * plotWidth / columns) from the plot's edge, so the
// bins are equally wide where the columns divide the plot's width, and at most one pixel
// apart otherwise. A 1D bar of height h > 0 covers max(1, round(h * plotHeight)) rows up
// from the bottom.
struct HistogramLayout {
  int width = 0;
  int height = 0;
  int plotX = 0;  // the plot's top-left pixel
  int plotY = 0;
  int plotWidth = 0;
  int plotHeight = 0;
  int columns = 0;
  int rows = 1;

  int plotBottom() const { return plotY + plotHeight; }
  int binLeft(int column) const { return plotX + int(int64_t(column) * plotWidth / columns); }
  // The top row of bin row `row`; binTop(-1) is the plot's bottom.
  int binTop(int row) const { return plotBottom() - int(int64_t(row + 1) * plotHeight / rows); }
  // Rows of a 1D bar of height `h` (0 for an unoccupied bin).
  int barPixels(double h, bool occupied) const;
};

// The margins around the plot: tick labels and axis labels left and below, the title above.
inline constexpr int kHistogramMarginLeft = 88;
inline constexpr int kHistogramMarginRight = 24;
inline constexpr int kHistogramMarginTop = 40;
inline constexpr int kHistogramMarginBottom = 64;
inline constexpr int kMinBarPlotHeight = 32;

// Throws voltra::Error naming the sizes (and columnsKey / rowsKey) when the bins do not fit
// at one pixel each or more.
HistogramLayout layOutHistogram(const HistogramChart& chart);

// The chart as premultiplied (here opaque) RGBA floats, row 0 at the top.
std::vector<float> drawHistogramChart(const HistogramChart& chart, const HistogramLayout& layout);

}  // namespace voltra::plot
