// A log-log chart as a raster: series as polylines with markers, a highlighted front
// (thick dashed line through ringed points), optional target points, decade grid and
// ticks, axis labels and a legend beside the plot. The study's error-versus-time figure.
#pragma once

#include <string>
#include <vector>

#include "plot/canvas.hpp"

namespace voltra::plot {

enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kTriangleDown, kPlus, kCross };

struct ChartPoint {
  double x = 0.0;
  double y = 0.0;
};

struct ChartSeries {
  std::string label;
  std::vector<ChartPoint> points;  // connected in this order
  Color color;
  Marker marker = Marker::kCircle;
  bool filled = true;
  bool connect = true;
  double lineWidth = 2.0;
};

struct LogLogChart {
  std::string title;
  std::string subtitle;
  std::string xLabel;
  std::string yLabel;
  std::vector<ChartSeries> series;
  std::vector<ChartPoint> front;  // drawn in order over the series
  std::string frontLabel;
  std::vector<ChartPoint> targets;
  std::string targetLabel;
  int width = 1280;
  int height = 800;
};

// Points that cannot sit on log axes (<= 0, not finite) are left out. The canvas is
// chart.width x chart.height, taller where the legend needs it.
Canvas drawLogLogChart(const LogLogChart& chart);
// Where the axes' frame sits on the canvas: the legend takes the right side.
Rect plotArea(const LogLogChart& chart);

// Marker `marker` of `radius` pixels centred at `centre`, filled or outlined.
void drawMarker(Canvas& canvas, Marker marker, Point centre, double radius, Color color, bool filled);

// Distinct colours for up to ten series, then repeating.
Color seriesColor(std::size_t index);

}  // namespace voltra::plot
