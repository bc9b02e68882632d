// A logarithmic axis spanning whole decades: its range from the data, positions along it,
// and the exponent of its decade labels (10 raised to it).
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

// The exponent of the label of 10^exponent as printed, with a typographic minus (U+2212)
// because the hyphen reads as a dash at superscript size.
std::string exponentText(int exponent);

}  // namespace voltra::plot
