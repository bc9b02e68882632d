// Drawing the chart's markers, lines and rings with cairo.
#include "plot/marks.hpp"

#include <cmath>

namespace voltra::plot {
namespace {

constexpr double kOutlineWidth = 2.0;
constexpr double kStrokeMarkerWidth = 2.5;  // plus and cross, which have no inside

void polygon(cairo_t* cr, std::span<const Point> vertices) {
  cairo_new_path(cr);
  for (const Point& v : vertices) cairo_line_to(cr, v.x, v.y);
  cairo_close_path(cr);
}

void fillOrOutline(cairo_t* cr, bool filled) {
  if (filled) {
    cairo_fill(cr);
  } else {
    cairo_set_line_width(cr, kOutlineWidth);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    cairo_stroke(cr);
  }
}

void segment(cairo_t* cr, Point a, Point b) {
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
}

}  // namespace

void setColor(cairo_t* cr, Color color) { cairo_set_source_rgba(cr, color.r, color.g, color.b, color.a); }

void drawMarker(cairo_t* cr, Marker marker, Point c, double r, Color color, bool filled) {
  setColor(cr, color);
  switch (marker) {
    case Marker::kCircle:
      cairo_new_path(cr);
      // Outlined, the stroke's outer edge is where the filled disc's edge would be.
      cairo_arc(cr, c.x, c.y, filled ? r : r - 0.5 * kOutlineWidth, 0.0, 2.0 * M_PI);
      cairo_close_path(cr);
      fillOrOutline(cr, filled);
      break;
    case Marker::kSquare: {
      const double h = r * 0.9;
      const Point v[4] = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
      polygon(cr, v);
      fillOrOutline(cr, filled);
      break;
    }
    case Marker::kTriangle:
    case Marker::kTriangleDown: {
      const double s = marker == Marker::kTriangle ? 1.0 : -1.0;
      const Point v[3] = {
          {c.x, c.y - s * r * 1.15}, {c.x + r * 1.1, c.y + s * r * 0.75}, {c.x - r * 1.1, c.y + s * r * 0.75}};
      polygon(cr, v);
      fillOrOutline(cr, filled);
      break;
    }
    case Marker::kDiamond: {
      const double h = r * 1.25;
      const Point v[4] = {{c.x, c.y - h}, {c.x + h, c.y}, {c.x, c.y + h}, {c.x - h, c.y}};
      polygon(cr, v);
      fillOrOutline(cr, filled);
      break;
    }
    case Marker::kPlus:
    case Marker::kCross: {
      const double d = marker == Marker::kCross ? r * 0.85 : r;
      cairo_new_path(cr);
      if (marker == Marker::kPlus) {
        segment(cr, {c.x - d, c.y}, {c.x + d, c.y});
        segment(cr, {c.x, c.y - d}, {c.x, c.y + d});
      } else {
        segment(cr, {c.x - d, c.y - d}, {c.x + d, c.y + d});
        segment(cr, {c.x - d, c.y + d}, {c.x + d, c.y - d});
      }
      cairo_set_line_width(cr, kStrokeMarkerWidth);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      cairo_stroke(cr);
      break;
    }
  }
}

void drawPolyline(cairo_t* cr, std::span<const Point> points, double width, Color color, std::span<const double> dash) {
  if (points.size() < 2) return;
  cairo_new_path(cr);
  for (const Point& p : points) cairo_line_to(cr, p.x, p.y);
  setColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_dash(cr, dash.data(), int(dash.size()), 0.0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void drawRing(cairo_t* cr, Point centre, double radius, double width, Color color) {
  cairo_new_path(cr);
  cairo_arc(cr, centre.x, centre.y, radius, 0.0, 2.0 * M_PI);
  cairo_close_path(cr);  // a join, not two caps, where the circle meets itself
  setColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void drawTargetMark(cairo_t* cr, Point centre) {
  drawMarker(cr, Marker::kPlus, centre, 11.0, kInk, true);
  drawRing(cr, centre, 7.0, 2.0, kInk);
}

}  // namespace voltra::plot
