#include "volume/transfer_function.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "volume/opacity.hpp"

namespace voltra {

TransferFunction::TransferFunction(std::vector<ControlPoint> points) : points_(std::move(points)) {
  if (points_.empty()) fail("transfer function: needs at least one control point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const ControlPoint& p = points_[i];
    const double values[] = {p.value, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a};
    for (double v : values) {
      if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
        fail("transfer function point ", i, ": every component must be a number in [0, 1], got ", v);
      }
    }
    if (i > 0 && p.value < points_[i - 1].value) {
      fail("transfer function point ", i, ": values must not decrease (", points_[i - 1].value, " then ", p.value, ")");
    }
  }
}

TransferFunction TransferFunction::ramp() {
  return TransferFunction({{0.0, {0.0, 0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0, 1.0}}});
}

glm::dvec4 TransferFunction::evaluate(double windowed) const {
  if (windowed <= points_.front().value) return points_.front().rgba;
  if (windowed >= points_.back().value) return points_.back().rgba;
  // First point strictly above: the segment [i-1, i] brackets the value.
  const auto upper = std::upper_bound(points_.begin(), points_.end(), windowed,
                                      [](double v, const ControlPoint& p) { return v < p.value; });
  const ControlPoint& b = *upper;
  const ControlPoint& a = *(upper - 1);
  const double t = (windowed - a.value) / (b.value - a.value);
  return a.rgba + t * (b.rgba - a.rgba);
}

double TransferFunction::maxAlpha(double lo, double hi) const {
  double result = std::max(evaluate(lo).a, evaluate(hi).a);
  for (const ControlPoint& p : points_) {
    if (p.value >= lo && p.value <= hi) result = std::max(result, p.rgba.a);
  }
  return result;
}

glm::dvec4 TransferLut::lookup(double windowed) const {
  const double x = std::clamp(windowed, 0.0, 1.0) * (size - 1);
  const int i = std::min(static_cast<int>(x), size - 2);
  const double f = x - i;
  glm::dvec4 a(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]);
  glm::dvec4 b(rgba[4 * i + 4], rgba[4 * i + 5], rgba[4 * i + 6], rgba[4 * i + 7]);
  return a + f * (b - a);
}

std::pair<int, int> TransferLut::entriesSpanned(double lo, double hi) const {
  lo = std::clamp(lo, 0.0, 1.0);
  hi = std::clamp(hi, 0.0, 1.0);
  return {std::clamp(static_cast<int>(std::floor(lo * (size - 1))), 0, size - 1),
          std::clamp(static_cast<int>(std::ceil(hi * (size - 1))), 0, size - 1)};
}

double TransferLut::maxOpacity(double lo, double hi) const {
  const auto [first, last] = entriesSpanned(lo, hi);
  double result = 0.0;
  for (int i = first; i <= last; ++i) result = std::max(result, double(rgba[4 * i + 3]));
  return result;
}

TransferLut bakeTransferLut(const TransferFunction& function, int size, double stepRatio) {
  if (size < 2) fail("transfer function table needs at least 2 entries, got ", size);
  TransferLut lut;
  lut.size = size;
  lut.stepRatio = stepRatio;
  lut.rgba.resize(std::size_t(size) * 4);
  for (int i = 0; i < size; ++i) {
    const glm::dvec4 c = function.evaluate(double(i) / (size - 1));
    lut.rgba[4 * i + 0] = static_cast<float>(c.r);
    lut.rgba[4 * i + 1] = static_cast<float>(c.g);
    lut.rgba[4 * i + 2] = static_cast<float>(c.b);
    lut.rgba[4 * i + 3] = static_cast<float>(opacityForLength(c.a, stepRatio));
  }
  return lut;
}

}  // namespace voltra
