#include "plot/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace voltra::plot {
namespace {

double distanceToSegment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double lengthSquared = dx * dx + dy * dy;
  double t = lengthSquared > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / lengthSquared : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A one-pixel-wide ramp: full inside, zero beyond half a pixel outside the edge.
float coverageOfDistance(double signedDistance) { return float(std::clamp(0.5 - signedDistance, 0.0, 1.0)); }

Rect segmentBounds(Point a, Point b, double margin) {
  return {std::min(a.x, b.x) - margin, std::min(a.y, b.y) - margin, std::max(a.x, b.x) + margin,
          std::max(a.y, b.y) + margin};
}

void stampSegment(Coverage& coverage, Point a, Point b, double halfWidth) {
  const Rect bounds = segmentBounds(a, b, halfWidth + 1.0);
  const int x0 = std::max(coverage.x0(), int(std::floor(bounds.x0))), x1 = std::min(coverage.x1(), int(std::ceil(bounds.x1)));
  const int y0 = std::max(coverage.y0(), int(std::floor(bounds.y0))), y1 = std::min(coverage.y1(), int(std::ceil(bounds.y1)));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const double d = distanceToSegment({x + 0.5, y + 0.5}, a, b);
      coverage.stamp(x, y, coverageOfDistance(d - halfWidth));
    }
  }
}

// The parts of a polyline that a dash pattern keeps, as separate polylines.
std::vector<std::vector<Point>> dashPieces(std::span<const Point> points, Dash dash) {
  std::vector<std::vector<Point>> pieces;
  if (dash.on <= 0.0 || points.size() < 2) {
    pieces.emplace_back(points.begin(), points.end());
    return pieces;
  }
  const double period = dash.on + std::max(dash.off, 0.0);
  double phase = 0.0;  // arc length into the current period
  std::vector<Point> current{points[0]};
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point a = points[i - 1];
    const Point b = points[i];
    double remaining = std::hypot(b.x - a.x, b.y - a.y);
    while (remaining > 0.0) {
      const bool on = phase < dash.on;
      const double boundary = on ? dash.on : period;
      const double advance = std::min(boundary - phase, remaining);
      const double f = advance / remaining;
      const Point next{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
      if (on) current.push_back(next);
      phase += advance;
      remaining -= advance;
      a = next;
      if (boundary - phase < 1e-9) phase = boundary;  // no endless creeping up to a boundary
      if (remaining < 1e-9) remaining = 0.0;
      if (phase >= period) phase = 0.0;
      if (on && phase >= dash.on) {
        pieces.push_back(std::move(current));
        current.clear();
      } else if (!on && phase == 0.0) {
        current = {a};
      }
    }
  }
  if (current.size() > 1) pieces.push_back(std::move(current));
  return pieces;
}

// Signed distance to a convex polygon: the largest signed distance to its edge lines
// (exact inside and along the edges, a slight underestimate beyond a vertex).
double convexSignedDistance(Point p, std::span<const Point> v) {
  double area = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point a = v[i], b = v[(i + 1) % v.size()];
    area += a.x * b.y - b.x * a.y;
  }
  const double orientation = area >= 0.0 ? 1.0 : -1.0;
  double distance = -1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point a = v[i], b = v[(i + 1) % v.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length == 0.0) continue;
    // Outward normal of edge a->b for the polygon's winding.
    const double nx = orientation * (b.y - a.y) / length, ny = -orientation * (b.x - a.x) / length;
    distance = std::max(distance, (p.x - a.x) * nx + (p.y - a.y) * ny);
  }
  return distance;
}

}  // namespace

Coverage::Coverage(int x0, int y0, int x1, int y1)
    : x0_(x0), y0_(y0), x1_(std::max(x0, x1)), y1_(std::max(y0, y1)),
      values_(std::size_t(x1_ - x0_) * std::size_t(y1_ - y0_), 0.0f) {}

void Coverage::stamp(int x, int y, float coverage) {
  if (x < x0_ || y < y0_ || x >= x1_ || y >= y1_ || coverage <= 0.0f) return;
  float& value = values_[std::size_t(y - y0_) * std::size_t(x1_ - x0_) + std::size_t(x - x0_)];
  value = std::max(value, std::min(coverage, 1.0f));
}

float Coverage::at(int x, int y) const {
  if (x < x0_ || y < y0_ || x >= x1_ || y >= y1_) return 0.0f;
  return values_[std::size_t(y - y0_) * std::size_t(x1_ - x0_) + std::size_t(x - x0_)];
}

Canvas::Canvas(int width, int height, Color background)
    : width_(std::max(width, 1)), height_(std::max(height, 1)), rgba_(std::size_t(width_) * height_ * 4) {
  for (std::size_t i = 0; i < rgba_.size(); i += 4) {
    rgba_[i] = background.r;
    rgba_[i + 1] = background.g;
    rgba_[i + 2] = background.b;
    rgba_[i + 3] = background.a;
  }
  resetClip();
}

Color Canvas::pixel(int x, int y) const {
  const std::size_t i = (std::size_t(y) * width_ + x) * 4;
  return {rgba_[i], rgba_[i + 1], rgba_[i + 2], rgba_[i + 3]};
}

void Canvas::setClip(Rect clip) {
  clip_ = {std::clamp(std::floor(clip.x0), 0.0, double(width_)), std::clamp(std::floor(clip.y0), 0.0, double(height_)),
           std::clamp(std::ceil(clip.x1), 0.0, double(width_)), std::clamp(std::ceil(clip.y1), 0.0, double(height_))};
}

void Canvas::resetClip() { clip_ = {0.0, 0.0, double(width_), double(height_)}; }

void Canvas::blend(int x, int y, Color color, float coverage) {
  if (x < clip_.x0 || y < clip_.y0 || x >= clip_.x1 || y >= clip_.y1) return;
  const float a = std::clamp(coverage, 0.0f, 1.0f) * color.a;
  if (a <= 0.0f) return;
  float* p = &rgba_[(std::size_t(y) * width_ + x) * 4];
  // Straight-alpha "over".
  const float outA = a + p[3] * (1.0f - a);
  const float src[3] = {color.r, color.g, color.b};
  for (int c = 0; c < 3; ++c) p[c] = outA > 0.0f ? (src[c] * a + p[c] * p[3] * (1.0f - a)) / outA : 0.0f;
  p[3] = outA;
}

void Canvas::fillRect(Rect rect, Color color) {
  const int x0 = int(std::floor(rect.x0)), x1 = int(std::ceil(rect.x1));
  const int y0 = int(std::floor(rect.y0)), y1 = int(std::ceil(rect.y1));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) blend(x, y, color, 1.0f);
  }
}

Coverage Canvas::coverageFor(Rect bounds) const {
  return Coverage(std::max(int(clip_.x0), int(std::floor(bounds.x0))), std::max(int(clip_.y0), int(std::floor(bounds.y0))),
                  std::min(int(clip_.x1), int(std::ceil(bounds.x1))), std::min(int(clip_.y1), int(std::ceil(bounds.y1))));
}

void Canvas::paint(const Coverage& coverage, Color color) {
  for (int y = coverage.y0(); y < coverage.y1(); ++y) {
    for (int x = coverage.x0(); x < coverage.x1(); ++x) blend(x, y, color, coverage.at(x, y));
  }
}

void Canvas::line(Point a, Point b, double width, Color color) {
  const Point points[2] = {a, b};
  polyline(points, width, color);
}

void Canvas::polyline(std::span<const Point> points, double width, Color color, Dash dash) {
  if (points.empty()) return;
  Rect bounds{points[0].x, points[0].y, points[0].x, points[0].y};
  for (const Point& p : points) {
    bounds = {std::min(bounds.x0, p.x), std::min(bounds.y0, p.y), std::max(bounds.x1, p.x), std::max(bounds.y1, p.y)};
  }
  const double halfWidth = 0.5 * width;
  const double margin = halfWidth + 1.0;
  Coverage coverage = coverageFor({bounds.x0 - margin, bounds.y0 - margin, bounds.x1 + margin, bounds.y1 + margin});
  for (const auto& piece : dashPieces(points, dash)) {
    if (piece.size() == 1) stampSegment(coverage, piece[0], piece[0], halfWidth);
    for (std::size_t i = 1; i < piece.size(); ++i) stampSegment(coverage, piece[i - 1], piece[i], halfWidth);
  }
  paint(coverage, color);
}

void Canvas::disc(Point centre, double radius, Color color) {
  Coverage coverage = coverageFor(segmentBounds(centre, centre, radius + 1.0));
  for (int y = coverage.y0(); y < coverage.y1(); ++y) {
    for (int x = coverage.x0(); x < coverage.x1(); ++x) {
      coverage.stamp(x, y, coverageOfDistance(std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y) - radius));
    }
  }
  paint(coverage, color);
}

void Canvas::ring(Point centre, double radius, double width, Color color) {
  Coverage coverage = coverageFor(segmentBounds(centre, centre, radius + width + 1.0));
  for (int y = coverage.y0(); y < coverage.y1(); ++y) {
    for (int x = coverage.x0(); x < coverage.x1(); ++x) {
      const double d = std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y);
      coverage.stamp(x, y, coverageOfDistance(std::abs(d - radius) - 0.5 * width));
    }
  }
  paint(coverage, color);
}

void Canvas::convexPolygon(std::span<const Point> vertices, Color color, double outline) {
  if (vertices.size() < 3) return;
  Rect bounds{vertices[0].x, vertices[0].y, vertices[0].x, vertices[0].y};
  for (const Point& p : vertices) {
    bounds = {std::min(bounds.x0, p.x), std::min(bounds.y0, p.y), std::max(bounds.x1, p.x), std::max(bounds.y1, p.y)};
  }
  const double margin = outline + 1.0;
  Coverage coverage = coverageFor({bounds.x0 - margin, bounds.y0 - margin, bounds.x1 + margin, bounds.y1 + margin});
  for (int y = coverage.y0(); y < coverage.y1(); ++y) {
    for (int x = coverage.x0(); x < coverage.x1(); ++x) {
      const double d = convexSignedDistance({x + 0.5, y + 0.5}, vertices);
      coverage.stamp(x, y, coverageOfDistance(outline > 0.0 ? std::abs(d) - 0.5 * outline : d));
    }
  }
  paint(coverage, color);
}

}  // namespace voltra::plot
