// The histograms a transition travels to (thesis §5, transitions D1, D2), computed
// deterministically: ranks by voxel index among the animated voxels, so that the CPU and
// the GPU agree exactly. Bins are those of anim/levels.hpp (binOfVoxel) over the whole
// bin range, so a histogram's axis is the window (intensity) or [0, m_max] (gradient).
#pragma once

#include <cstdint>
#include <vector>

#include "anim/voxel_attributes.hpp"
#include "scene/scene_enums.hpp"

namespace voltra::anim {

struct Histogram1d {
  DelayAttribute attribute = DelayAttribute::kIntensity;
  int bins = 0;
  std::vector<uint64_t> counts;       // per bin
  std::vector<uint32_t> binOfVoxel;   // per animated voxel
  std::vector<uint32_t> rankOfVoxel;  // per animated voxel: 1-based, by voxel index within its bin (D1)
  uint64_t maxCount = 0;              // C_max
};

// `attribute` is intensity or gradient; `bins` in [1, 65536].
Histogram1d histogram1d(const VoxelAttributes& attributes, DelayAttribute attribute, int bins);

struct Histogram2d {
  int intensityBins = 0;
  int gradientBins = 0;
  std::vector<uint64_t> counts;      // intensity bin fastest
  std::vector<uint32_t> binOfVoxel;  // per animated voxel: intensity bin + intensityBins * gradient bin
  uint64_t maxCount = 0;

  // The bin's shade for an image of the histogram, log counts: ln(1 + c) / ln(1 + C_max), so a
  // bin holding one voxel still shows.
  double logShade(std::size_t bin) const;
};

Histogram2d histogram2d(const VoxelAttributes& attributes, int intensityBins, int gradientBins);

// D2: a 1D histogram's vertical coordinate in [0, 1] of the voxel of rank r (1-based) when
// the fullest bin holds C_max: linear (r - 1/2) / C_max; log ln(r) / ln(C_max) (0 if C_max = 1).
double barHeight(uint32_t rank, uint64_t maxCount, HistogramScale scale);

}  // namespace voltra::anim
