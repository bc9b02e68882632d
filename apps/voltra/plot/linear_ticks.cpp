#include "plot/linear_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace voltra::plot {

LinearTicks linearTicks(double lo, double hi, int maxTicks) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi) || maxTicks < 2)
    fail("linearTicks: range [", lo, ", ", hi, "] with ", maxTicks, " ticks");
  LinearTicks ticks;
  if (lo == hi) {
    ticks.values = {lo};
    return ticks;
  }
  const double rough = (hi - lo) / (maxTicks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double multiple : {1.0, 2.0, 5.0, 10.0}) {
    ticks.step = multiple * decade;
    if (std::floor(hi / ticks.step + 1e-9) - std::ceil(lo / ticks.step - 1e-9) + 1 <= maxTicks) break;
  }
  // The tolerance keeps the ends when lo or hi is a multiple of the step up to rounding.
  for (double k = std::ceil(lo / ticks.step - 1e-9); k <= std::floor(hi / ticks.step + 1e-9); ++k)
    ticks.values.push_back(k * ticks.step);
  return ticks;
}

std::string tickLabel(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0"
  char text[64];
  if (std::abs(value) >= 1e6) {
    std::snprintf(text, sizeof(text), "%.3g", value);
  } else {
    const int decimals = step > 0.0 ? std::max(0, int(-std::floor(std::log10(step) + 1e-9))) : 0;
    std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  }
  return text;
}

}  // namespace voltra::plot
