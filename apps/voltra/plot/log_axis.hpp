// A logarithmic axis spanning whole decades: its range from the data, positions along it,
// and the labels of its decade ticks ("1e-3", "0.01", "1", "100", "1e4").
#pragma once

#include <string>

namespace voltra::plot {

struct LogAxis {
  int minExponent = 0;  // the axis spans [10^minExponent, 10^maxExponent]
  int maxExponent = 1;

  // The smallest whole-decade axis holding [lo, hi] (both > 0), at least one decade wide.
  static LogAxis enclosing(double lo, double hi);
  // Position of `value` along the axis, 0 at the low end and 1 at the high end.
  double fraction(double value) const;
};

// The label of 10^exponent: plain decimals from 0.01 to 1000, "1eN" beyond.
std::string decadeLabel(int exponent);

}  // namespace voltra::plot
