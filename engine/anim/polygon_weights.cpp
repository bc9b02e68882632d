#include "anim/polygon_weights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace voltra::anim {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

double squaredExtent(std::span<const glm::dvec2> points) {
  glm::dvec2 lo = points[0], hi = points[0];
  for (const glm::dvec2& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec2 e = hi - lo;
  return glm::dot(e, e);
}

double signedArea(std::span<const glm::dvec2> polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
}

// Unit weight on one edge's two ends, the rest zero.
std::vector<double> edgeWeights(std::size_t n, std::size_t edge, double along) {
  std::vector<double> weights(n, 0.0);
  weights[edge] += 1.0 - along;
  weights[(edge + 1) % n] += along;
  return weights;
}

}  // namespace

glm::dvec3 barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
  const glm::dvec2 corners[] = {a, b, c};
  if (!(std::abs(d) >= 1e-12 * squaredExtent(corners)))
    fail("degenerate triangle of endpoints (", a.x, ", ", a.y, "), (", b.x, ", ", b.y, "), (", c.x, ", ", c.y,
         "): its vertices lie on one line");
  const double l1 = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / d;
  const double l2 = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / d;
  return {l1, l2, 1.0 - l1 - l2};
}

BoundaryPoint nearestBoundaryPoint(glm::dvec2 p, std::span<const glm::dvec2> polygon) {
  BoundaryPoint best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const glm::dvec2 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double along = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const glm::dvec2 q = along == 1.0 ? b : a + along * ab;
    const double distance = glm::dot(p - q, p - q);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = {q, i, along};
    }
  }
  return best;
}

bool insidePolygon(glm::dvec2 p, std::span<const glm::dvec2> polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const glm::dvec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

std::vector<double> meanValueWeights(glm::dvec2 p, std::span<const glm::dvec2> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) fail("mean value coordinates need a polygon of at least 3 endpoints, got ", n);
  const double extent2 = squaredExtent(polygon);
  if (!(std::abs(signedArea(polygon)) >= 1e-12 * extent2))
    fail("the polygon of ", n, " endpoints has no area (its vertices lie on one line)");
  if (!insidePolygon(p, polygon)) {
    // (5.3) needs weights >= 0: outside points take the nearest boundary point's weights.
    const BoundaryPoint q = nearestBoundaryPoint(p, polygon);
    return edgeWeights(n, q.edge, q.along);
  }
  // Tolerances relative to the polygon's size: closer than this is on the vertex or edge.
  const double tiny = 1e-14 * std::sqrt(extent2);
  std::vector<glm::dvec2> d(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = polygon[i] - p;
    r[i] = glm::length(d[i]);
    if (r[i] <= tiny) {
      std::vector<double> unit(n, 0.0);
      unit[i] = 1.0;
      return unit;
    }
  }
  std::vector<double> tanHalf(n);  // tan(alpha_i / 2), alpha_i the signed angle at p of [p, P_i, P_i+1]
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    const double twiceArea = cross(d[i], d[next]);
    const double dot = glm::dot(d[i], d[next]);
    if (std::abs(twiceArea) <= 1e-14 * r[i] * r[next] && dot < 0.0) return edgeWeights(n, i, r[i] / (r[i] + r[next]));
    tanHalf[i] = (r[i] * r[next] - dot) / twiceArea;
  }
  std::vector<double> weights(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    weights[i] = (tanHalf[(i + n - 1) % n] + tanHalf[i]) / r[i];
    sum += weights[i];
  }
  for (double& w : weights) w /= sum;
  return weights;
}

std::vector<double> weightState(glm::dvec2 p, std::span<const glm::dvec2> polygon) {
  if (polygon.size() != 3) return meanValueWeights(p, polygon);
  const glm::dvec3 l = barycentric(p, polygon[0], polygon[1], polygon[2]);
  const double tiny = 1e-14 * std::sqrt(squaredExtent(polygon));
  for (std::size_t i = 0; i < 3; ++i) {
    if (glm::length(p - polygon[i]) <= tiny) {
      std::vector<double> unit(3, 0.0);
      unit[i] = 1.0;
      return unit;
    }
  }
  if (l.x < 0.0 || l.y < 0.0 || l.z < 0.0) {
    const BoundaryPoint q = nearestBoundaryPoint(p, polygon);
    return edgeWeights(3, q.edge, q.along);
  }
  return {l.x, l.y, l.z};
}

}  // namespace voltra::anim
