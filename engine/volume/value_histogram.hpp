// The histogram of a volume's finite values, and what the defaults read from it:
// percentiles (the default window) and Otsu's threshold (the default iso value).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "volume/volume.hpp"

namespace voltra {

class ValueHistogram {
 public:
  // Exact bins (one per value) for integer types whose range spans fewer than 65536
  // values, else 4096 bins over the finite range. A sparse volume counts the voxels that
  // differ from its background: its inactive space (most of a sparse grid's box) would
  // otherwise put every statistic on the background.
  explicit ValueHistogram(const Volume& volume);

  std::uint64_t total() const { return total_; }
  // The value below which `fraction` of the counted voxels lie: linear inside a bin
  // (an exact bin holds one value: the value itself); the range's maximum past the end.
  double percentile(double fraction) const;
  // Otsu's threshold of the voxels whose values lie in [lo, hi]: the value that splits them
  // into the two classes of largest between-class variance, halfway between the last value
  // of the lower class and the first of the upper one (exact bins), or at the bin edge.
  // The midpoint of [lo, hi] where fewer than two distinct values lie in it.
  double otsuThreshold(double lo, double hi) const;

 private:
  double binLow(std::size_t b) const { return min_ + double(b) / scale_; }
  double binCentre(std::size_t b) const { return exact_ ? binLow(b) : binLow(b) + 0.5 / scale_; }

  double min_ = 0.0, max_ = 0.0, scale_ = 1.0;  // bin b starts at min_ + b / scale_
  bool exact_ = false;
  std::vector<std::uint64_t> counts_;
  std::uint64_t total_ = 0;
};

}  // namespace voltra
