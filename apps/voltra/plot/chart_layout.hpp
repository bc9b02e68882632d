// Where everything of a log-log chart goes, in pixels, decided before anything is drawn:
// the axes' decades from the data, the plot frame, the wrapped subtitle and legend rows.
// Plain data, so that the figure's geometry can be checked without reading pixels.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "plot/log_axis.hpp"
#include "plot/log_chart.hpp"

namespace voltra::plot {

// Pixel coordinates, y down; pixel (i, j) covers [i, i+1) x [j, j+1).
struct Point {
  double x = 0.0, y = 0.0;
};

struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool contains(Point p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

struct ChartAxes {
  LogAxis x;
  LogAxis y;
};

// The whole decades holding every plottable point of the series, the front and the
// targets; one decade, [1, 10] on both axes, when there is none.
ChartAxes chartAxes(const LogLogChart& chart);

enum class LegendSample { kSeries, kFront, kTargets };

struct LegendRow {
  LegendSample sample = LegendSample::kSeries;
  std::size_t series = 0;          // the index into chart.series, for kSeries
  std::vector<std::string> lines;  // the label, wrapped to the legend's width
  Point sampleCentre;              // where the sample of line and marker is centred
  Point textOrigin;                // the start of the first line's baseline
  double bottom = 0.0;             // the row's lowest pixel row, exclusive
};

struct ChartLayout {
  int width = 0;  // the figure's size: the chart's, taller where the legend needs it
  int height = 0;
  Point titleOrigin;
  std::vector<std::string> subtitleLines;
  Point subtitleOrigin;     // the first line's baseline start
  double lineHeight = 0.0;  // of the subtitle's and the legend's text
  Rect plot;                // the axes' frame
  ChartAxes axes;
  Rect legend;                        // the panel beside the plot, as tall as its rows
  std::vector<LegendRow> legendRows;  // labelled series in order, then the front, then the targets

  // Where a plottable data point lands.
  Point at(ChartPoint p) const;
};

// Throws voltra::Error when the chart is smaller than kMinChartWidth x kMinChartHeight.
ChartLayout layOutChart(const LogLogChart& chart);

// Below this the tick labels, the legend and the plot no longer fit beside each other.
inline constexpr int kMinChartWidth = 480;
inline constexpr int kMinChartHeight = 320;

}  // namespace voltra::plot
