#include "plot/log_axis.hpp"

#include <algorithm>
#include <cmath>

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

std::string decadeLabel(int exponent) {
  // Plain decimals near 1, powers of ten elsewhere. A table rather than string appends,
  // which g++ 12 warns about wrongly (a known false positive of its -Wrestrict).
  constexpr const char* kPlain[] = {"0.01", "0.1", "1", "10", "100", "1000"};
  if (exponent >= -2 && exponent <= 3) return kPlain[exponent + 2];
  std::string label = "1e";
  label += std::to_string(exponent);
  return label;
}

}  // namespace voltra::plot
