#include "volume/value_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace voltra {

ValueHistogram::ValueHistogram(const Volume& volume) {
  const ValueRange range = volume.range();
  min_ = range.min;
  max_ = range.max;
  exact_ = isInteger(volume.type()) && range.max - range.min < 65536.0;
  const std::size_t bins = exact_ ? std::size_t(range.max - range.min) + 1 : 4096;
  scale_ = exact_ ? 1.0 : (range.max > range.min ? double(bins) / (range.max - range.min) : 1.0);
  counts_.assign(bins, 0);
  const std::optional<float> background = volume.sparseBackground();
  volume.forEachValue([&](double x, std::uint64_t count) {
    if (!std::isfinite(x) || (background && x == double(*background))) return;
    counts_[std::min(bins - 1, std::size_t((x - min_) * scale_))] += count;
    total_ += count;
  });
}

double ValueHistogram::percentile(double fraction) const {
  const double target = fraction * double(total_);
  double seen = 0.0;
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    if (seen + double(counts_[b]) >= target && counts_[b] > 0) {
      const double t = exact_ ? 0.0 : (target - seen) / double(counts_[b]);
      return min_ + (double(b) + t) / scale_;
    }
    seen += double(counts_[b]);
  }
  return max_;
}

double ValueHistogram::otsuThreshold(double lo, double hi) const {
  // Sums over the bins in [lo, hi], each bin at its centre.
  std::vector<std::size_t> bins;
  double count = 0.0, sum = 0.0;
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    const double x = binCentre(b);
    if (counts_[b] == 0 || x < lo || x > hi) continue;
    bins.push_back(b);
    count += double(counts_[b]);
    sum += double(counts_[b]) * x;
  }
  if (bins.size() < 2) return 0.5 * (lo + hi);
  // Between-class variance of the split after bins[k], up to the constant factor 1 / count^2:
  // (sum0 * count - sum * count0)^2 / (count0 * count1).
  double count0 = 0.0, sum0 = 0.0, best = -1.0;
  std::size_t split = 0;
  for (std::size_t k = 0; k + 1 < bins.size(); ++k) {
    count0 += double(counts_[bins[k]]);
    sum0 += double(counts_[bins[k]]) * binCentre(bins[k]);
    const double count1 = count - count0;
    const double d = sum0 * count - sum * count0;
    const double variance = d * d / (count0 * count1);
    if (variance > best) {
      best = variance;
      split = k;
    }
  }
  if (exact_) return 0.5 * (binCentre(bins[split]) + binCentre(bins[split + 1]));
  return binLow(bins[split] + 1);
}

}  // namespace voltra
