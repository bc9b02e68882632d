#include "view/value_bins.hpp"

#include <cmath>

#include "core/error.hpp"

namespace voltra::view {

ValueBins binValues(const Volume& volume, int bins) {
  if (bins < 1) fail("histogram: ", bins, " bins");
  ValueBins out;
  out.counts.assign(bins, 0);
  const ValueRange range = volume.range();
  out.lo = range.min;
  out.hi = range.max > range.min ? range.max : range.min + 1.0;
  const double scale = bins / (out.hi - out.lo);
  volume.forEachValue([&](double v, std::uint64_t count) {
    if (!std::isfinite(v)) return;
    const double position = (v - out.lo) * scale;
    const int b = position >= bins ? bins - 1 : position < 0.0 ? 0 : static_cast<int>(position);
    out.counts[b] += count;
  });
  return out;
}

std::vector<double> windowedCounts(const ValueBins& fine, glm::dvec2 window, int bins) {
  std::vector<double> out(bins > 0 ? bins : 0, 0.0);
  if (bins < 1 || !(window.y > window.x)) return out;
  const double width = (fine.hi - fine.lo) / static_cast<double>(fine.counts.size());
  for (std::size_t b = 0; b < fine.counts.size(); ++b) {
    const double centre = fine.lo + (static_cast<double>(b) + 0.5) * width;
    const double position = (centre - window.x) / (window.y - window.x) * bins;
    if (position < 0.0 || position >= bins) continue;
    out[static_cast<int>(position)] += static_cast<double>(fine.counts[b]);
  }
  return out;
}

}  // namespace voltra::view
