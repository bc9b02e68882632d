#include "plot/log_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/bitmap_font.hpp"
#include "plot/log_axis.hpp"

namespace voltra::plot {
namespace {

constexpr Color kInk{0.1f, 0.1f, 0.1f, 1.0f};
constexpr Color kMajorGrid{0.82f, 0.82f, 0.82f, 1.0f};
constexpr Color kMinorGrid{0.93f, 0.93f, 0.93f, 1.0f};
constexpr Color kFront{0.0f, 0.0f, 0.0f, 0.75f};
constexpr int kTextScale = 2;
constexpr int kTitleScale = 3;
constexpr double kMarkerRadius = 5.0;
constexpr double kFrontRingRadius = 9.5;
constexpr int kLegendWidth = 420;

bool plottable(ChartPoint p) { return std::isfinite(p.x) && std::isfinite(p.y) && p.x > 0.0 && p.y > 0.0; }

struct Frame {
  Rect plot;
  LogAxis x;
  LogAxis y;
  Point at(ChartPoint p) const {
    return {plot.x0 + x.fraction(p.x) * (plot.x1 - plot.x0), plot.y1 - y.fraction(p.y) * (plot.y1 - plot.y0)};
  }
};

std::vector<Point> placed(const Frame& frame, const std::vector<ChartPoint>& points) {
  std::vector<Point> out;
  for (const ChartPoint& p : points) {
    if (plottable(p)) out.push_back(frame.at(p));
  }
  return out;
}

// Greedy word wrap to at most `columns` characters a line (a longer word is cut).
std::vector<std::string> wrap(const std::string& text, std::size_t columns) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(start, end - start);
    start = end + 1;
    while (word.size() > columns) {
      if (!line.empty()) lines.push_back(std::move(line)), line.clear();
      lines.push_back(word.substr(0, columns));
      word.erase(0, columns);
    }
    if (!line.empty() && line.size() + 1 + word.size() > columns) lines.push_back(std::move(line)), line.clear();
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void drawGrid(Canvas& canvas, const Frame& frame) {
  const Rect& r = frame.plot;
  for (int e = frame.x.minExponent; e < frame.x.maxExponent; ++e) {
    for (int m = 2; m <= 9; ++m) {
      const double px = frame.at({m * std::pow(10.0, e), 1.0}).x;
      canvas.line({px, r.y0}, {px, r.y1}, 1.0, kMinorGrid);
    }
  }
  for (int e = frame.y.minExponent; e < frame.y.maxExponent; ++e) {
    for (int m = 2; m <= 9; ++m) {
      const double py = frame.at({1.0, m * std::pow(10.0, e)}).y;
      canvas.line({r.x0, py}, {r.x1, py}, 1.0, kMinorGrid);
    }
  }
  for (int e = frame.x.minExponent; e <= frame.x.maxExponent; ++e) {
    const double px = frame.at({std::pow(10.0, e), 1.0}).x;
    canvas.line({px, r.y0}, {px, r.y1}, 1.0, kMajorGrid);
  }
  for (int e = frame.y.minExponent; e <= frame.y.maxExponent; ++e) {
    const double py = frame.at({1.0, std::pow(10.0, e)}).y;
    canvas.line({r.x0, py}, {r.x1, py}, 1.0, kMajorGrid);
  }
}

void drawAxes(Canvas& canvas, const Frame& frame, const LogLogChart& chart) {
  const Rect& r = frame.plot;
  const Point corners[5] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}, {r.x0, r.y0}};
  canvas.polyline(corners, 1.5, kInk);
  const int glyph = textHeight(kTextScale);
  for (int e = frame.x.minExponent; e <= frame.x.maxExponent; ++e) {
    const double px = frame.at({std::pow(10.0, e), 1.0}).x;
    canvas.line({px, r.y1}, {px, r.y1 + 8}, 1.5, kInk);
    const std::string label = decadeLabel(e);
    drawText(canvas, int(px) - textWidth(label, kTextScale) / 2, int(r.y1) + 14, label, kTextScale, kInk);
    if (e == frame.x.maxExponent) break;
    for (int m = 2; m <= 9; ++m) {
      const double minor = frame.at({m * std::pow(10.0, e), 1.0}).x;
      canvas.line({minor, r.y1}, {minor, r.y1 + 4}, 1.0, kInk);
    }
  }
  for (int e = frame.y.minExponent; e <= frame.y.maxExponent; ++e) {
    const double py = frame.at({1.0, std::pow(10.0, e)}).y;
    canvas.line({r.x0 - 8, py}, {r.x0, py}, 1.5, kInk);
    const std::string label = decadeLabel(e);
    drawText(canvas, int(r.x0) - 14 - textWidth(label, kTextScale), int(py) - glyph / 2, label, kTextScale, kInk);
    if (e == frame.y.maxExponent) break;
    for (int m = 2; m <= 9; ++m) {
      const double minor = frame.at({1.0, m * std::pow(10.0, e)}).y;
      canvas.line({r.x0 - 4, minor}, {r.x0, minor}, 1.0, kInk);
    }
  }
  const int xLabelWidth = textWidth(chart.xLabel, kTextScale);
  drawText(canvas, int(0.5 * (r.x0 + r.x1)) - xLabelWidth / 2, int(r.y1) + 44, chart.xLabel, kTextScale, kInk);
  const int yLabelWidth = textWidth(chart.yLabel, kTextScale);
  drawTextUpwards(canvas, 14, int(0.5 * (r.y0 + r.y1)) + yLabelWidth / 2, chart.yLabel, kTextScale, kInk);
}

void drawSeries(Canvas& canvas, const Frame& frame, const ChartSeries& series) {
  const std::vector<Point> points = placed(frame, series.points);
  if (series.connect && points.size() > 1) canvas.polyline(points, series.lineWidth, series.color);
  for (const Point& p : points) drawMarker(canvas, series.marker, p, kMarkerRadius, series.color, series.filled);
}

void drawFront(Canvas& canvas, const Frame& frame, const std::vector<ChartPoint>& front) {
  const std::vector<Point> points = placed(frame, front);
  if (points.size() > 1) canvas.polyline(points, 4.0, kFront, {14.0, 8.0});
  for (const Point& p : points) canvas.ring(p, kFrontRingRadius, 2.5, kFront);
}

void drawTargets(Canvas& canvas, const Frame& frame, const std::vector<ChartPoint>& targets) {
  for (const Point& p : placed(frame, targets)) {
    drawMarker(canvas, Marker::kPlus, p, 11.0, kInk, true);
    canvas.ring(p, 7.0, 2.0, kInk);
  }
}

// One legend row: a sample of the line and marker, then the label wrapped to the panel.
// Returns its height; with no canvas it only measures.
template <typename Sample>
int legendEntry(Canvas* canvas, int x, int y, int width, const std::string& label, Sample&& sample) {
  const int glyph = textHeight(kTextScale);
  const int line = kLineHeight * kTextScale;
  const std::size_t columns = std::size_t(std::max(8, (width - 52) / (kCellWidth * kTextScale)));
  const std::vector<std::string> lines = wrap(label, columns);
  if (canvas) {
    sample(*canvas, Point{x + 20.0, y + glyph * 0.5});
    for (std::size_t i = 0; i < lines.size(); ++i) drawText(*canvas, x + 52, y + int(i) * line, lines[i], kTextScale, kInk);
  }
  return int(std::max<std::size_t>(lines.size(), 1)) * line + 10;
}

// Draws the legend into `panel` (or only measures it, with no canvas); returns its height.
int legend(Canvas* canvas, const LogLogChart& chart, Rect panel) {
  int y = int(panel.y0);
  const int x = int(panel.x0);
  const int width = int(panel.x1 - panel.x0);
  for (const ChartSeries& series : chart.series) {
    if (series.label.empty()) continue;
    y += legendEntry(canvas, x, y, width, series.label, [&](Canvas& c, Point p) {
      if (series.connect) c.line({p.x - 18, p.y}, {p.x + 18, p.y}, series.lineWidth, series.color);
      drawMarker(c, series.marker, p, kMarkerRadius, series.color, series.filled);
    });
  }
  if (!chart.front.empty() && !chart.frontLabel.empty()) {
    y += legendEntry(canvas, x, y, width, chart.frontLabel, [&](Canvas& c, Point p) {
      c.polyline(std::vector<Point>{{p.x - 18, p.y}, {p.x + 18, p.y}}, 4.0, kFront, {9.0, 5.0});
      c.ring(p, kFrontRingRadius, 2.5, kFront);
    });
  }
  if (!chart.targets.empty() && !chart.targetLabel.empty()) {
    y += legendEntry(canvas, x, y, width, chart.targetLabel, [&](Canvas& c, Point p) {
      drawMarker(c, Marker::kPlus, p, 11.0, kInk, true);
      c.ring(p, 7.0, 2.0, kInk);
    });
  }
  return y - int(panel.y0);
}

Rect legendPanel(const LogLogChart& chart, const Rect& plot) {
  return {plot.x1 + 24.0, plot.y0, double(chart.width - 12), plot.y1};
}

}  // namespace

Color seriesColor(std::size_t index) {
  // Ten colours that stay apart for common colour-vision deficiencies (after Okabe-Ito,
  // extended with darker tones).
  static constexpr Color kPalette[] = {
      {0.00f, 0.45f, 0.70f, 1.0f}, {0.90f, 0.38f, 0.00f, 1.0f}, {0.00f, 0.62f, 0.45f, 1.0f},
      {0.80f, 0.47f, 0.65f, 1.0f}, {0.34f, 0.71f, 0.91f, 1.0f}, {0.84f, 0.15f, 0.16f, 1.0f},
      {0.55f, 0.42f, 0.10f, 1.0f}, {0.40f, 0.20f, 0.60f, 1.0f}, {0.45f, 0.45f, 0.45f, 1.0f},
      {0.75f, 0.70f, 0.00f, 1.0f},
  };
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

void drawMarker(Canvas& canvas, Marker marker, Point c, double radius, Color color, bool filled) {
  const double outline = filled ? 0.0 : 2.0;
  const double r = radius;
  switch (marker) {
    case Marker::kCircle:
      filled ? canvas.disc(c, r, color) : canvas.ring(c, r - 1.0, 2.0, color);
      break;
    case Marker::kSquare: {
      const double h = r * 0.9;
      const Point v[4] = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
      canvas.convexPolygon(v, color, outline);
      break;
    }
    case Marker::kTriangle:
    case Marker::kTriangleDown: {
      const double s = marker == Marker::kTriangle ? 1.0 : -1.0;
      const Point v[3] = {{c.x, c.y - s * r * 1.15}, {c.x + r * 1.1, c.y + s * r * 0.75}, {c.x - r * 1.1, c.y + s * r * 0.75}};
      canvas.convexPolygon(v, color, outline);
      break;
    }
    case Marker::kDiamond: {
      const double h = r * 1.25;
      const Point v[4] = {{c.x, c.y - h}, {c.x + h, c.y}, {c.x, c.y + h}, {c.x - h, c.y}};
      canvas.convexPolygon(v, color, outline);
      break;
    }
    case Marker::kPlus:
      canvas.line({c.x - r, c.y}, {c.x + r, c.y}, 2.5, color);
      canvas.line({c.x, c.y - r}, {c.x, c.y + r}, 2.5, color);
      break;
    case Marker::kCross:
      canvas.line({c.x - r, c.y - r}, {c.x + r, c.y + r}, 2.5, color);
      canvas.line({c.x - r, c.y + r}, {c.x + r, c.y - r}, 2.5, color);
      break;
  }
}

namespace {

constexpr double kPlotLeft = 112.0;
constexpr int kSubtitleTop = 52;

std::vector<std::string> subtitleLines(const LogLogChart& chart) {
  if (chart.subtitle.empty()) return {};
  const int columns = (chart.width - int(kPlotLeft) - 12) / (kCellWidth * kTextScale);
  return wrap(chart.subtitle, std::size_t(std::max(columns, 8)));
}

}  // namespace

Rect plotArea(const LogLogChart& chart) {
  const std::size_t lines = subtitleLines(chart).size();
  const double top = lines == 0 ? 64.0 : double(kSubtitleTop + int(lines) * kLineHeight * kTextScale + 16);
  return {kPlotLeft, top, double(chart.width - kLegendWidth - 24), double(chart.height - 78)};
}

Canvas drawLogLogChart(const LogLogChart& requested) {
  // A long legend makes the canvas taller rather than running off its bottom.
  LogLogChart chart = requested;
  const Rect area = plotArea(chart);
  const int legendBottom = int(area.y0) + legend(nullptr, chart, legendPanel(chart, area)) + 12;
  chart.height = std::max(chart.height, legendBottom);
  Canvas canvas(chart.width, chart.height, {1.0f, 1.0f, 1.0f, 1.0f});
  double xLo = std::numeric_limits<double>::infinity(), xHi = 0.0;
  double yLo = std::numeric_limits<double>::infinity(), yHi = 0.0;
  auto include = [&](const std::vector<ChartPoint>& points) {
    for (const ChartPoint& p : points) {
      if (!plottable(p)) continue;
      xLo = std::min(xLo, p.x), xHi = std::max(xHi, p.x);
      yLo = std::min(yLo, p.y), yHi = std::max(yHi, p.y);
    }
  };
  for (const ChartSeries& series : chart.series) include(series.points);
  include(chart.front);
  include(chart.targets);
  if (!(xHi > 0.0)) xLo = 1.0, xHi = 10.0, yLo = 1.0, yHi = 10.0;  // nothing to plot: an empty decade

  Frame frame{plotArea(chart), LogAxis::enclosing(xLo, xHi), LogAxis::enclosing(yLo, yHi)};
  drawText(canvas, int(frame.plot.x0), 16, chart.title, kTitleScale, kInk);
  const std::vector<std::string> subtitle = subtitleLines(chart);
  for (std::size_t i = 0; i < subtitle.size(); ++i) {
    drawText(canvas, int(frame.plot.x0), kSubtitleTop + int(i) * kLineHeight * kTextScale, subtitle[i], kTextScale, kInk);
  }

  canvas.setClip(frame.plot);
  drawGrid(canvas, frame);
  for (const ChartSeries& series : chart.series) drawSeries(canvas, frame, series);
  drawFront(canvas, frame, chart.front);
  drawTargets(canvas, frame, chart.targets);
  canvas.resetClip();
  drawAxes(canvas, frame, chart);
  legend(&canvas, chart, legendPanel(chart, frame.plot));
  return canvas;
}

}  // namespace voltra::plot
