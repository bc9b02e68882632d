#include "anim/ptf.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra::anim {

Ptf Ptf::identity() { return Ptf({{0.0, 0.0}, {1.0, 1.0}}); }

Ptf Ptf::fromPoints(std::vector<glm::dvec2> points) {
  if (points.size() < 2) fail("animation.ptf.points: needs at least 2 points, got ", points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec2 p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0)
      fail("animation.ptf.points[", i, "]: (", p.x, ", ", p.y, ") must lie in [0, 1]^2");
    if (i > 0 && !(p.x > points[i - 1].x && p.y > points[i - 1].y))
      fail("animation.ptf.points[", i, "]: (", p.x, ", ", p.y, ") must increase in t and t' over the point before");
  }
  if (points.front() != glm::dvec2(0.0)) fail("animation.ptf.points[0]: must be [0, 0] (f(0) = 0)");
  if (points.back() != glm::dvec2(1.0))
    fail("animation.ptf.points[", points.size() - 1, "]: must be [1, 1] (f(1) = 1)");
  return Ptf(std::move(points));
}

Ptf Ptf::fromCounts(std::span<const uint64_t> counts, double uniformShare) {
  if (!(uniformShare >= 0.0 && uniformShare <= 1.0))
    fail("animation.ptf_uniform_share: ", uniformShare, ", must be in [0, 1]");
  double total = 0.0;
  for (const uint64_t c : counts) total += double(c);
  if (counts.empty() || total == 0.0) return identity();
  const double levels = double(counts.size());
  std::vector<glm::dvec2> knots{{0.0, 0.0}};
  double cumulative = 0.0;
  for (std::size_t p = 0; p < counts.size(); ++p) {
    cumulative += (1.0 - uniformShare) * double(counts[p]) + uniformShare * total / levels;
    knots.push_back({p + 1 == counts.size() ? 1.0 : std::min(1.0, cumulative / total), double(p + 1) / levels});
  }
  return Ptf(std::move(knots));
}

double Ptf::operator()(double t) const {
  if (t <= 0.0) return knots_.front().y;
  if (t >= 1.0) return knots_.back().y;
  // The last knot at or before t; the next one lies after t, so equal t-knots resolve to the upper value.
  const auto after =
      std::upper_bound(knots_.begin(), knots_.end(), t, [](double v, const glm::dvec2& k) { return v < k.x; });
  const glm::dvec2 a = *(after - 1), b = *after;
  return a.y + (b.y - a.y) * ((t - a.x) / (b.x - a.x));
}

double Ptf::inverse(double tPrime) const {
  if (tPrime <= 0.0) return 0.0;
  if (tPrime >= 1.0) return knots_.back().x;
  const auto after =
      std::lower_bound(knots_.begin(), knots_.end(), tPrime, [](const glm::dvec2& k, double v) { return k.y < v; });
  const glm::dvec2 a = *(after - 1), b = *after;
  return a.x + (b.x - a.x) * ((tPrime - a.y) / (b.y - a.y));
}

Ptf Ptf::reflected() const {
  std::vector<glm::dvec2> knots;
  knots.reserve(knots_.size());
  for (auto k = knots_.rbegin(); k != knots_.rend(); ++k) knots.push_back(glm::dvec2(1.0) - *k);
  return Ptf(std::move(knots));
}

bool Ptf::isIdentity() const {
  for (const glm::dvec2& k : knots_) {
    if (k.x != k.y) return false;
  }
  return true;
}

}  // namespace voltra::anim
