// Whether a volume is a label map (a segmentation, an atlas): integer values, few of them,
// each filling regions many voxels across. What `labels: "auto"` and `voltra info` read.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "volume/volume.hpp"

namespace voltra {

// More distinct values than this is not a label map (atlases have tens to a few hundred).
constexpr std::size_t kMaxLabelValues = 256;
// Among pairs of neighbouring voxels along x that are not both the most common value, at
// most this fraction may differ: label regions are many voxels across, while quantised
// measurements change value between most neighbours (measured on ../shared/data: the frog's
// tissue labels 0.14; 8-bit scans and simulations 0.76 to 0.97).
constexpr double kMaxLabelChangeFraction = 0.35;

struct LabelStatistics {
  // Sorted; empty where a value is not an integer or there are more than kMaxLabelValues.
  std::vector<double> values;
  // The change fraction above (1 where there is no pair to count).
  double changeFraction = 1.0;
};

// Dense volumes only (a sparse grid is a float field: nullopt).
std::optional<LabelStatistics> labelStatistics(const Volume& volume);

// At least two distinct values, every one of them counted, and regions, not noise.
bool isLabelMap(const LabelStatistics& statistics);

}  // namespace voltra
