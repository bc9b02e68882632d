#include "anim/histogram.hpp"

#include <algorithm>
#include <cmath>

#include "anim/levels.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

void requireBins(int bins, const char* key) {
  if (bins < 1 || bins > 65536) fail("animation.bins.", key, ": ", bins, " bins, must be in [1, 65536]");
}

}  // namespace

Histogram1d histogram1d(const VoxelAttributes& attributes, DelayAttribute attribute, int bins) {
  if (attribute != DelayAttribute::kIntensity && attribute != DelayAttribute::kGradient)
    fail("a 1D histogram is of intensity or gradient, not of \"", nameOf(attribute), "\"");
  requireBins(bins, nameOf(attribute).data());
  Histogram1d histogram;
  histogram.attribute = attribute;
  histogram.bins = bins;
  histogram.counts.assign(std::size_t(bins), 0);
  histogram.binOfVoxel.reserve(attributes.voxels.size());
  histogram.rankOfVoxel.reserve(attributes.voxels.size());
  // The voxels come in index order, so the running count is the rank by index (D1).
  for (const AnimatedVoxel& voxel : attributes.voxels) {
    const int bin = binOfVoxel(voxel, attribute, bins, attributes.gradientMax);
    const uint64_t rank = ++histogram.counts[std::size_t(bin)];
    histogram.binOfVoxel.push_back(uint32_t(bin));
    histogram.rankOfVoxel.push_back(uint32_t(rank));
    histogram.maxCount = std::max(histogram.maxCount, rank);
  }
  return histogram;
}

Histogram2d histogram2d(const VoxelAttributes& attributes, int intensityBins, int gradientBins) {
  requireBins(intensityBins, "intensity");
  requireBins(gradientBins, "gradient");
  Histogram2d histogram;
  histogram.intensityBins = intensityBins;
  histogram.gradientBins = gradientBins;
  histogram.counts.assign(std::size_t(intensityBins) * std::size_t(gradientBins), 0);
  histogram.binOfVoxel.reserve(attributes.voxels.size());
  for (const AnimatedVoxel& voxel : attributes.voxels) {
    const int i = binOfVoxel(voxel, DelayAttribute::kIntensity, intensityBins, attributes.gradientMax);
    const int g = binOfVoxel(voxel, DelayAttribute::kGradient, gradientBins, attributes.gradientMax);
    const uint32_t bin = uint32_t(i) + uint32_t(intensityBins) * uint32_t(g);
    histogram.maxCount = std::max(histogram.maxCount, ++histogram.counts[bin]);
    histogram.binOfVoxel.push_back(bin);
  }
  return histogram;
}

double Histogram2d::logShade(std::size_t bin) const {
  if (maxCount == 0) return 0.0;
  return std::log1p(double(counts.at(bin))) / std::log1p(double(maxCount));
}

double barHeight(uint32_t rank, uint64_t maxCount, HistogramScale scale) {
  if (scale == HistogramScale::kLinear) return (double(rank) - 0.5) / double(maxCount);
  if (maxCount <= 1) return 0.0;
  return std::log(double(rank)) / std::log(double(maxCount));
}

}  // namespace voltra::anim
