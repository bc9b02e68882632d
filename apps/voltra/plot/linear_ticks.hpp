// Tick values of a linear axis: multiples of 1, 2 or 5 times a power of ten, and their
// labels with just the decimals the step needs.
#pragma once

#include <string>
#include <vector>

namespace voltra::plot {

struct LinearTicks {
  double step = 0.0;
  std::vector<double> values;  // ascending, inside [lo, hi]
};

// At most `maxTicks` (>= 2) ticks in [lo, hi], the finest 1-2-5 step that keeps to it.
// lo == hi gives the one tick lo.
LinearTicks linearTicks(double lo, double hi, int maxTicks);
// `value` with the decimals that `step` needs ("0.25", "-1000", "3e+06" beyond 1e6).
std::string tickLabel(double value, double step);

}  // namespace voltra::plot
