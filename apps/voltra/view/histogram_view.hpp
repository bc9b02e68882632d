// What the 2D histogram panel draws: the 2D histogram (intensity x gradient magnitude) of
// the voxels a transition animates, from the same attributes buildTransition computes (the
// transfer function's splat table, animation.select), and per bin how many voxels of the
// trajectories' neighbourhood it holds (brushing), whichever way it is selected.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "anim/voxel_attributes.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::view {

// The voxels the transfer function shows that animation.select keeps (all it shows without
// `animation`). `scene` has its window resolved.
anim::VoxelAttributes viewedAttributes(const Scene& scene, const Volume& volume);

struct HistogramView {
  int columns = 0;                   // intensity bins
  int rows = 0;                      // gradient bins, row 0 the lowest
  std::vector<uint64_t> counts;      // column fastest
  std::vector<uint64_t> neighbours;  // per bin, the neighbourhood's voxels; all 0 without trajectories
  uint64_t maxCount = 0;
  uint64_t neighbourhood = 0;      // the neighbourhood's voxels in all
  glm::dvec2 intensityRange{0.0};  // the window, raw values
  double gradientMax = 0.0;        // m_max in raw units per world unit
};

HistogramView histogramView(const Scene& scene, const Volume& volume, const anim::VoxelAttributes& attributes,
                            int columns, int rows);

}  // namespace voltra::view
