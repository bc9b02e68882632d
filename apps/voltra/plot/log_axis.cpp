// Decade ranges and positions along a log axis.
#include "plot/log_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace voltra::plot {

LogAxis LogAxis::enclosing(double lo, double hi) {
  // A little room so that a point just above a decade does not sit on the frame.
  constexpr double kPad = 0.02;
  LogAxis axis;
  axis.minExponent = int(std::floor(std::log10(lo) - kPad));
  axis.maxExponent = std::max(axis.minExponent + 1, int(std::ceil(std::log10(hi) + kPad)));
  return axis;
}

double LogAxis::fraction(double value) const {
  return (std::log10(value) - minExponent) / double(maxExponent - minExponent);
}

std::string exponentText(int exponent) {
  std::string text = exponent < 0 ? "\u2212" : "";
  text += std::to_string(std::abs(exponent));
  return text;
}

}  // namespace voltra::plot
