#include "volume/label_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace voltra {
namespace {

// The distinct values and their counts, or nullopt once a value is not an integer or
// there are more than kMaxLabelValues of them.
template <typename T>
std::optional<std::vector<std::pair<T, std::uint64_t>>> distinctValues(std::span<const T> voxels) {
  std::vector<std::pair<T, std::uint64_t>> values;
  if constexpr (std::is_integral_v<T>) {
    std::vector<std::uint64_t> counts(65536, 0);  // every 16-bit value, offset to start at 0
    const int offset = std::is_signed_v<T> ? 32768 : 0;
    for (const T v : voxels) ++counts[std::size_t(int(v) + offset)];
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (counts[i] == 0) continue;
      if (values.size() == kMaxLabelValues) return std::nullopt;
      values.emplace_back(T(int(i) - offset), counts[i]);
    }
  } else {
    for (const T v : voxels) {
      if (!(std::floor(v) == v)) return std::nullopt;  // also NaN and infinities
      auto at = std::lower_bound(values.begin(), values.end(), v, [](const auto& e, T x) { return e.first < x; });
      if (at != values.end() && at->first == v) {
        ++at->second;
        continue;
      }
      if (values.size() == kMaxLabelValues) return std::nullopt;
      values.insert(at, {v, 1});
    }
  }
  return values;
}

// Pairs of neighbours along x, except those where both hold `background`, that differ.
template <typename T>
double changeFraction(std::span<const T> voxels, int rowLength, T background) {
  std::uint64_t counted = 0, changed = 0;
  for (std::size_t row = 0; row + std::size_t(rowLength) <= voxels.size(); row += std::size_t(rowLength)) {
    for (int x = 0; x + 1 < rowLength; ++x) {
      const T a = voxels[row + std::size_t(x)], b = voxels[row + std::size_t(x) + 1];
      if (a == background && b == background) continue;
      ++counted;
      changed += a != b ? 1 : 0;
    }
  }
  return counted == 0 ? 1.0 : double(changed) / double(counted);
}

}  // namespace

std::optional<LabelStatistics> labelStatistics(const Volume& volume) {
  if (volume.isSparse()) return std::nullopt;
  return volume.visit([&](auto voxels) {
    using T = typename decltype(voxels)::value_type;
    LabelStatistics statistics;
    const auto values = distinctValues<std::remove_const_t<T>>(voxels);
    if (!values) return statistics;
    T mode = values->front().first;
    std::uint64_t modeCount = 0;
    for (const auto& [value, count] : *values) {
      statistics.values.push_back(double(value));
      if (count > modeCount) {
        mode = value;
        modeCount = count;
      }
    }
    statistics.changeFraction = changeFraction(voxels, volume.dims().x, mode);
    return statistics;
  });
}

bool isLabelMap(const LabelStatistics& statistics) {
  return statistics.values.size() >= 2 && statistics.changeFraction <= kMaxLabelChangeFraction;
}

}  // namespace voltra
