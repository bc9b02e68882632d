// Gridlines, frame, ticks and labels of the log-log chart's two axes.
#include "plot/axis_drawing.hpp"

#include <cmath>
#include <string>

#include "plot/chart_text.hpp"
#include "plot/marks.hpp"

namespace voltra::plot {
namespace {

constexpr Color kMajorGrid{0.80f, 0.80f, 0.80f, 1.0f};
constexpr Color kMinorGrid{0.92f, 0.92f, 0.92f, 1.0f};
constexpr double kMajorTick = 7.0;
constexpr double kMinorTick = 4.0;
constexpr double kExponentRise = 6.0;  // the superscript's baseline above the 10's

// A 1-pixel line at pixel centres, so that it stays one crisp pixel wide instead of two
// half-covered ones.
double crisp(double v) { return std::floor(v) + 0.5; }

void line(cairo_t* cr, double x0, double y0, double x1, double y1, double width, Color color) {
  cairo_new_path(cr);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  setColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_stroke(cr);
}

// Calls visit(exponent, multiple, position) for every decade (multiple 1) and, between
// decades, the multiples 2..9 of a log axis, `position` along it in pixels.
template <typename Visit>
void forEachTick(const LogAxis& axis, double low, double high, Visit&& visit) {
  for (int e = axis.minExponent; e <= axis.maxExponent; ++e) {
    for (int m = 1; m <= (e == axis.maxExponent ? 1 : 9); ++m) {
      visit(e, m, low + axis.fraction(m * std::pow(10.0, e)) * (high - low));
    }
  }
}

struct DecadeLabel {
  std::string base = "10";
  std::string exponent;
  double baseWidth = 0.0;
  double width = 0.0;
};

DecadeLabel decadeLabel(cairo_t* cr, int exponent) {
  DecadeLabel label;
  label.exponent = exponentText(exponent);
  useFont(cr, TextRole::kTick);
  label.baseWidth = textWidth(cr, label.base);
  useFont(cr, TextRole::kExponent);
  label.width = label.baseWidth + 1.0 + textWidth(cr, label.exponent);
  return label;
}

void showDecadeLabel(cairo_t* cr, const DecadeLabel& label, double x, double baseline) {
  setColor(cr, kInk);
  useFont(cr, TextRole::kTick);
  showText(cr, x, baseline, label.base);
  useFont(cr, TextRole::kExponent);
  showText(cr, x + label.baseWidth + 1.0, baseline - kExponentRise, label.exponent);
}

}  // namespace

void drawGrid(cairo_t* cr, const ChartLayout& layout) {
  const Rect& r = layout.plot;
  // Minor lines first, so that the decades' darker lines stay on top where they meet.
  for (int pass = 0; pass < 2; ++pass) {
    const bool major = pass == 1;
    const Color color = major ? kMajorGrid : kMinorGrid;
    forEachTick(layout.axes.x, r.x0, r.x1, [&](int, int m, double x) {
      if ((m == 1) == major) line(cr, crisp(x), r.y0, crisp(x), r.y1, 1.0, color);
    });
    forEachTick(layout.axes.y, r.y1, r.y0, [&](int, int m, double y) {
      if ((m == 1) == major) line(cr, r.x0, crisp(y), r.x1, crisp(y), 1.0, color);
    });
  }
}

void drawAxes(cairo_t* cr, const ChartLayout& layout, const LogLogChart& chart) {
  const Rect& r = layout.plot;
  cairo_new_path(cr);
  cairo_rectangle(cr, crisp(r.x0), crisp(r.y0), crisp(r.x1) - crisp(r.x0), crisp(r.y1) - crisp(r.y0));
  setColor(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  forEachTick(layout.axes.x, r.x0, r.x1, [&](int e, int m, double x) {
    line(cr, crisp(x), crisp(r.y1), crisp(x), crisp(r.y1) + (m == 1 ? kMajorTick : kMinorTick), 1.0, kInk);
    if (m != 1) return;
    const DecadeLabel label = decadeLabel(cr, e);
    showDecadeLabel(cr, label, x - 0.5 * label.width, r.y1 + 26.0);
  });
  forEachTick(layout.axes.y, r.y1, r.y0, [&](int e, int m, double y) {
    line(cr, crisp(r.x0) - (m == 1 ? kMajorTick : kMinorTick), crisp(y), crisp(r.x0), crisp(y), 1.0, kInk);
    if (m != 1) return;
    const DecadeLabel label = decadeLabel(cr, e);
    showDecadeLabel(cr, label, r.x0 - 11.0 - label.width, y + 5.0);
  });

  useFont(cr, TextRole::kBody);
  setColor(cr, kInk);
  showText(cr, 0.5 * (r.x0 + r.x1) - 0.5 * textWidth(cr, chart.xLabel), r.y1 + 56.0, chart.xLabel);
  // The y label reads bottom to top: a quarter turn counter-clockwise about its baseline.
  cairo_save(cr);
  cairo_translate(cr, 28.0, 0.5 * (r.y0 + r.y1));
  cairo_rotate(cr, -0.5 * M_PI);
  showText(cr, -0.5 * textWidth(cr, chart.yLabel), 0.0, chart.yLabel);
  cairo_restore(cr);
}

}  // namespace voltra::plot
