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
  std::string label;
  if (exponent >= 0 && exponent <= 3) {
    label.assign("1").append(std::size_t(exponent), '0');
  } else if (exponent < 0 && exponent >= -2) {
    label.assign("0.").append(std::size_t(-exponent - 1), '0').append("1");
  } else {
    label.assign("1e").append(std::to_string(exponent));
  }
  return label;
}

}  // namespace voltra::plot
