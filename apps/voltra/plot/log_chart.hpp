// A log-log chart as data, and its drawing into a PNG file: series as polylines with
// markers, a highlighted front (thick dashed line through ringed points), optional target
// points, decade grid and ticks, axis labels and a legend. The study's error-versus-time figure.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace voltra::plot {

// Straight (not premultiplied) RGBA in [0, 1].
struct Color {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kTriangleDown, kPlus, kCross };

struct ChartPoint {
  double x = 0.0;
  double y = 0.0;
};

struct ChartSeries {
  std::string label;               // empty: not in the legend
  std::vector<ChartPoint> points;  // connected in this order
  Color color;
  Marker marker = Marker::kCircle;
  bool filled = true;
  bool connect = true;
  double lineWidth = 2.0;
  bool dashed = false;  // a dashed line: an estimate beside the measured series of its colour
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
  int width = 1280;  // pixels; the figure grows taller where the legend needs it
  int height = 800;
};

// Whether log axes can show `p`: both coordinates finite and above 0. Other points are
// left out of the axes' range and of the drawing.
bool plottable(ChartPoint p);

// Draws `chart` and writes it as an 8-bit RGBA PNG at `path`, through a temporary file
// beside it. Throws voltra::Error naming the file when the folder is missing, the size is
// too small or cairo fails; nothing is left at `path` then.
void writeLogLogChart(const LogLogChart& chart, const std::filesystem::path& path);

// Distinct colours for up to ten series, then repeating.
Color seriesColor(std::size_t index);

}  // namespace voltra::plot
