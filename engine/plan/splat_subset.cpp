#include "plan/splat_subset.hpp"

#include <algorithm>
#include <cmath>

#include "reference/hash.hpp"

namespace voltra {

SplatSubset splatSubset(std::optional<int> budget, std::size_t count) {
  if (!budget || count <= std::size_t(*budget)) return {};
  const double fraction = double(*budget) / double(count);
  // At least one hash value drawn; below kAll, since the budget is smaller than the list.
  const auto threshold = uint32_t(std::clamp(std::round(fraction * SplatSubset::kAll), 1.0, SplatSubset::kAll - 1.0));
  return {.threshold = threshold, .exponent = double(SplatSubset::kAll) / threshold};
}

bool keptBySubset(uint32_t voxel, const SplatSubset& subset) {
  return (reference::pcgHash(voxel) >> 8u) < subset.threshold;
}

double subsetOpacity(double opacity, const SplatSubset& subset) {
  if (subset.exponent == 1.0) return opacity;
  return 1.0 - std::pow(std::clamp(1.0 - opacity, 0.0, 1.0), subset.exponent);
}

SubsetRecords subsetRecords(std::span<const shader::SplatRecord> splats, const SplatSubset& subset) {
  SubsetRecords records;
  records.keptBefore.reserve(splats.size() + 1);
  records.keptBefore.push_back(0);
  for (std::size_t i = 0; i < splats.size(); ++i) {
    if (keptBySubset(splats[i].voxel, subset)) records.indices.push_back(uint32_t(i));
    records.keptBefore.push_back(uint32_t(records.indices.size()));
  }
  return records;
}

}  // namespace voltra
