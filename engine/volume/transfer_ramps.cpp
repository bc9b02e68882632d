#include "volume/transfer_ramps.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

#include "volume/opacity.hpp"

namespace voltra {
namespace {

// The ramp that takes a channel group from point a to point b.
TransferRamp rampBetween(const ControlPoint& a, const ControlPoint& b, glm::dvec4 delta) {
  const double width = b.value - a.value;
  return {
      .start = a.value, .rate = width > 0.0 ? 1.0 / width : kJumpRate, .bias = width > 0.0 ? 0.0 : 1.0, .delta = delta};
}

// Do the colours of points (first, last) lie within the tolerance of the straight line
// from `first` to `last`? Between points both are linear, so the points bound the error.
bool colorsOnChord(const std::vector<ControlPoint>& points, std::size_t first, std::size_t last) {
  const ControlPoint& a = points[first];
  const ControlPoint& b = points[last];
  const double width = b.value - a.value;
  for (std::size_t k = first + 1; k < last; ++k) {
    const double t = width > 0.0 ? (points[k].value - a.value) / width : 1.0;
    const glm::dvec3 chord = glm::dvec3(a.rgba) + t * (glm::dvec3(b.rgba) - glm::dvec3(a.rgba));
    const glm::dvec3 error = glm::abs(chord - glm::dvec3(points[k].rgba));
    if (std::max({error.r, error.g, error.b}) > kColorMergeTolerance) return false;
  }
  return true;
}

}  // namespace

double TransferRamp::weight(double windowed) const { return std::clamp((windowed - start) * rate + bias, 0.0, 1.0); }

glm::dvec4 TransferRamps::evaluate(double windowed) const {
  glm::dvec4 f = base;
  for (const TransferRamp& ramp : alpha) f.a += ramp.delta.a * ramp.weight(windowed);
  for (const TransferRamp& ramp : color) f += glm::dvec4(glm::dvec3(ramp.delta), 0.0) * ramp.weight(windowed);
  return f;
}

glm::dvec4 TransferRamps::classify(double windowed) const {
  const glm::dvec4 f = evaluate(windowed);
  return {glm::dvec3(f), opacityForLength(std::clamp(f.a, 0.0, 1.0), std::ldexp(1.0, stepExponent))};
}

TransferRamps makeTransferRamps(const TransferFunction& function, int stepExponent) {
  const std::vector<ControlPoint>& points = function.points();
  TransferRamps ramps;
  ramps.base = points.front().rgba;
  ramps.stepExponent = stepExponent;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double change = points[i].rgba.a - points[i - 1].rgba.a;
    if (change != 0.0) ramps.alpha.push_back(rampBetween(points[i - 1], points[i], {0.0, 0.0, 0.0, change}));
  }
  // Colour: the longest runs of pieces on one line, greedily from the first point.
  for (std::size_t first = 0; first + 1 < points.size();) {
    std::size_t last = first + 1;
    while (last + 1 < points.size() && colorsOnChord(points, first, last + 1)) ++last;
    const glm::dvec3 change = glm::dvec3(points[last].rgba) - glm::dvec3(points[first].rgba);
    if (change != glm::dvec3(0.0))
      ramps.color.push_back(rampBetween(points[first], points[last], glm::dvec4(change, 0.0)));
    first = last;
  }
  return ramps;
}

std::optional<int> powerOfTwoExponent(double stepRatio) {
  if (!(stepRatio > 0.0) || !std::isfinite(stepRatio)) return std::nullopt;
  int exponent = 0;
  const double mantissa = std::frexp(stepRatio, &exponent);  // stepRatio = mantissa 2^exponent
  if (mantissa != 0.5) return std::nullopt;
  exponent -= 1;
  if (exponent < kMinStepExponent || exponent > kMaxStepExponent) return std::nullopt;
  return exponent;
}

std::optional<TransferRamps> exactTransferRamps(const TransferFunction& function, double stepRatio,
                                                std::string* whyNot) {
  const auto fail = [&](std::string reason) -> std::optional<TransferRamps> {
    if (whyNot) *whyNot = std::move(reason);
    return std::nullopt;
  };
  const std::optional<int> exponent = powerOfTwoExponent(stepRatio);
  if (!exponent) {
    std::ostringstream reason;
    reason << "the step (" << stepRatio << " voxels) is not a power of two from 2^" << kMinStepExponent << " to 2^"
           << kMaxStepExponent;
    return fail(reason.str());
  }
  TransferRamps ramps = makeTransferRamps(function, *exponent);
  const std::size_t most = std::max(ramps.alpha.size(), ramps.color.size());
  if (most > std::size_t(kMaxTransferRamps)) {
    return fail("the transfer function has " + std::to_string(most) + " pieces in one channel group, more than " +
                std::to_string(kMaxTransferRamps));
  }
  return ramps;
}

int rampCapacity(int count) { return count <= 0 ? 0 : int(std::bit_ceil(unsigned(count))); }

void boundOpacityForSkipping(TransferLut& lut, const TransferFunction& function) {
  // A value range [lo, hi] reads the entries from floor(lo M) to ceil(hi M) (M = size - 1),
  // so entry i must bound f at x_i = i / M, and each open interval (x_i, x_i+1) must be
  // bounded by one of its two entries. The entries already hold f(x_i); an interval whose
  // supremum (a spike inside it, a jump at its end) exceeds both raises the larger one, so
  // that an entry where f is 0 stays 0 where it can (a ramp rising from a transparent
  // background must not make the background's bricks resident).
  const int size = lut.size;
  std::vector<double> bound(size);
  for (int i = 0; i < size; ++i) bound[i] = lut.rgba[4 * std::size_t(i) + 3];
  for (int i = 0; i + 1 < size; ++i) {
    const double supremum =
        opacityForLength(function.maxAlpha(double(i) / (size - 1), double(i + 1) / (size - 1)), lut.stepRatio);
    if (supremum <= std::max(bound[i], bound[i + 1])) continue;
    bound[bound[i] > bound[i + 1] ? i : i + 1] = supremum;
  }
  for (int i = 0; i < size; ++i) {
    // A positive opacity stays positive in float, however small.
    const double b = bound[i];
    const float stored = b > 0.0 ? std::max(static_cast<float>(b), std::numeric_limits<float>::denorm_min()) : 0.0f;
    lut.rgba[4 * std::size_t(i) + 3] = std::max(lut.rgba[4 * std::size_t(i) + 3], stored);
  }
}

}  // namespace voltra
