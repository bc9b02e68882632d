#include "anim/levels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace voltra::anim {

int binOf(double unit, int bins) {
  const double scaled = std::floor(unit * double(bins));
  return int(std::clamp(scaled, 0.0, double(bins - 1)));
}

double attributeValue(const AnimatedVoxel& voxel, DelayAttribute attribute) {
  switch (attribute) {
    case DelayAttribute::kX: return voxel.grid.x;
    case DelayAttribute::kY: return voxel.grid.y;
    case DelayAttribute::kZ: return voxel.grid.z;
    case DelayAttribute::kIntensity: return voxel.intensity;
    case DelayAttribute::kGradient: return voxel.gradient;
  }
  return 0.0;
}

int binCountOf(const VoxelAttributes& attributes, DelayAttribute attribute, int bins) {
  switch (attribute) {
    case DelayAttribute::kX: return attributes.dims.x;
    case DelayAttribute::kY: return attributes.dims.y;
    case DelayAttribute::kZ: return attributes.dims.z;
    default: return bins;
  }
}

int binOfVoxel(const AnimatedVoxel& voxel, DelayAttribute attribute, int binCount, double gradientMax) {
  switch (attribute) {
    case DelayAttribute::kX: return voxel.grid.x;
    case DelayAttribute::kY: return voxel.grid.y;
    case DelayAttribute::kZ: return voxel.grid.z;
    case DelayAttribute::kIntensity: return binOf(voxel.intensity, binCount);
    case DelayAttribute::kGradient: return gradientMax > 0.0 ? binOf(voxel.gradient / gradientMax, binCount) : 0;
  }
  return 0;
}

LevelTable quantize(const VoxelAttributes& attributes, DelayAttribute attribute, int bins) {
  const int binCount = binCountOf(attributes, attribute, bins);
  if (binCount < 1 || binCount > 65536)
    fail("animation.bins.", nameOf(attribute), ": ", binCount, " bins, must be in [1, 65536]");
  LevelTable table;
  table.attribute = attribute;
  table.binCount = binCount;
  if (attributes.voxels.empty()) return table;
  std::vector<int> binOfEach(attributes.voxels.size());
  int lowest = binCount, highest = -1;
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
    binOfEach[v] = binOfVoxel(attributes.voxels[v], attribute, binCount, attributes.gradientMax);
    lowest = std::min(lowest, binOfEach[v]);
    highest = std::max(highest, binOfEach[v]);
  }
  table.firstBin = lowest;
  const std::size_t levels = std::size_t(highest - lowest + 1);
  table.counts.assign(levels, 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  table.valueRanges.assign(levels, ValueRange{kInf, -kInf});
  table.levelOfVoxel.resize(attributes.voxels.size());
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
    const uint32_t level = uint32_t(binOfEach[v] - lowest);
    table.levelOfVoxel[v] = level;
    ++table.counts[level];
    const double value = attributeValue(attributes.voxels[v], attribute);
    ValueRange& range = table.valueRanges[level];
    range.min = std::min(range.min, value);
    range.max = std::max(range.max, value);
  }
  return table;
}

}  // namespace voltra::anim
