// A float RGBA raster (straight alpha, row 0 at the top) with anti-aliased drawing:
// lines and polylines of any width (optionally dashed), discs, rings and convex polygons.
// Coordinates are continuous: pixel (x, y) covers [x, x+1) x [y, y+1). Shapes are first
// rasterised into a coverage mask and then blended once, so overlapping pieces of one
// shape (the joins of a polyline) do not darken.
#pragma once

#include <span>
#include <vector>

namespace voltra::plot {

struct Color {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

struct Point {
  double x = 0.0, y = 0.0;
};

struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// Dash pattern along a polyline's arc length, in pixels; `on` = 0 draws it solid.
struct Dash {
  double on = 0.0;
  double off = 0.0;
};

// Per-pixel coverage in [0, 1] of one shape over the pixel window [x0, x1) x [y0, y1),
// combined by maximum.
class Coverage {
 public:
  Coverage(int x0, int y0, int x1, int y1);
  void stamp(int x, int y, float coverage);
  float at(int x, int y) const;
  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int x1() const { return x1_; }
  int y1() const { return y1_; }

 private:
  int x0_, y0_, x1_, y1_;
  std::vector<float> values_;
};

class Canvas {
 public:
  Canvas(int width, int height, Color background);

  int width() const { return width_; }
  int height() const { return height_; }
  Color pixel(int x, int y) const;
  // Straight RGBA floats, width * height * 4; opaque wherever the background was.
  const std::vector<float>& rgba() const { return rgba_; }

  // Drawing is limited to `clip` (whole pixels), the whole canvas by default.
  void setClip(Rect clip);
  void resetClip();

  // `color` over pixel (x, y) with `coverage` in [0, 1]; outside the clip: nothing.
  void blend(int x, int y, Color color, float coverage);
  void fillRect(Rect rect, Color color);  // pixel-aligned, no anti-aliasing
  void line(Point a, Point b, double width, Color color);
  void polyline(std::span<const Point> points, double width, Color color, Dash dash = {});
  void disc(Point centre, double radius, Color color);
  void ring(Point centre, double radius, double width, Color color);
  // `vertices` of a convex polygon in either winding; filled, or outlined `outline` wide.
  void convexPolygon(std::span<const Point> vertices, Color color, double outline = 0.0);

 private:
  // The pixel window a shape with these bounds touches, clipped.
  Coverage coverageFor(Rect bounds) const;
  void paint(const Coverage& coverage, Color color);

  int width_;
  int height_;
  std::vector<float> rgba_;
  Rect clip_;
};

}  // namespace voltra::plot
