#include "volume/column_extrema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"

namespace voltra {

std::optional<double> columnExtremePercentile(const Volume& volume, int axis, ColumnExtreme extreme, double threshold,
                                              double fraction) {
  if (volume.isSparse()) fail("columnExtremePercentile: a sparse volume has no dense columns");
  if (axis < 0 || axis > 2) fail("columnExtremePercentile: axis ", axis, " is not 0, 1 or 2");
  const glm::ivec3 dims = volume.dims();
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;  // the image axes of the columns
  const bool maxima = extreme == ColumnExtreme::kMaximum;
  // Per column, the extreme of its finite values (the volume is x fastest: walking in
  // storage order and folding each voxel into its column keeps the reads sequential).
  const double none = maxima ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  std::vector<double> columns(std::size_t(dims[u]) * std::size_t(dims[v]), none);
  volume.visit([&](auto voxels) {
    std::size_t i = 0;
    for (int z = 0; z < dims.z; ++z) {
      for (int y = 0; y < dims.y; ++y) {
        for (int x = 0; x < dims.x; ++x, ++i) {
          const glm::ivec3 p(x, y, z);
          const double value = double(voxels[i]);
          if (!std::isfinite(value)) continue;
          double& column = columns[std::size_t(p[u]) + std::size_t(dims[u]) * std::size_t(p[v])];
          column = maxima ? std::max(column, value) : std::min(column, value);
        }
      }
    }
  });
  std::vector<double> qualifying;
  for (const double c : columns) {
    if (maxima ? c > threshold : c < threshold) qualifying.push_back(c);
  }
  if (qualifying.empty()) return std::nullopt;
  // Minima are ranked from the top, so that the same fraction is the mirrored percentile.
  const double rank = std::clamp(maxima ? fraction : 1.0 - fraction, 0.0, 1.0) * double(qualifying.size() - 1);
  const auto nth = qualifying.begin() + std::ptrdiff_t(std::lround(rank));
  std::nth_element(qualifying.begin(), nth, qualifying.end());
  return *nth;
}

}  // namespace voltra
