// The extremes of a volume's columns along one index axis: what an axis-aligned MIP (or
// MinIP) shows in each pixel. The default MIP window is read from their distribution, so
// that the picture, not the voxels, decides how much of it saturates.
#pragma once

#include <optional>

#include "volume/volume.hpp"

namespace voltra {

enum class ColumnExtreme { kMaximum, kMinimum };

// The `fraction` percentile of the maxima (kMaximum) of the columns along `axis` (0, 1, 2)
// whose maximum is above `threshold`, or of the minima (kMinimum) of those whose minimum is
// below it; exact (the value of a column). nullopt when no column qualifies. Dense only.
std::optional<double> columnExtremePercentile(const Volume& volume, int axis, ColumnExtreme extreme, double threshold,
                                              double fraction);

}  // namespace voltra
