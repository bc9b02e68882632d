// The neighbourhood whose trajectories are drawn (the scene key `trajectories.select`,
// thesis §6.1.2, linking and brushing): the animated voxels a value window, a sphere or box
// in the volume and a rectangle or disc in the 2D histogram all hold, and the 2D histogram's
// bins they fall in (the bins to highlight).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "anim/histogram.hpp"
#include "anim/voxel_attributes.hpp"
#include "scene/animation_settings.hpp"
#include "volume/volume.hpp"

namespace voltra::anim {

// The voxel's place in the 2D histogram's normalized coordinates: (intensity, m / m_max),
// v = 0 when m_max = 0 (every voxel in the lowest gradient bin, as binOfVoxel puts it).
glm::dvec2 histogramCoordinates(const AnimatedVoxel& voxel, double gradientMax);

// Whether the point lies in the region; borders belong to it.
bool inHistogramRegion(const HistogramRegion& region, glm::dvec2 point);

// Whether an animated voxel of `attributes` (m_max = attributes.gradientMax) lies in
// `selection`: the window, sphere and box of anim::selected, and the histogram region.
bool inNeighbourhood(const Volume& volume, const VoxelSelection& selection, const AnimatedVoxel& voxel,
                     double gradientMax);

// Per bin of `histogram` (computed from `attributes`): how many of its voxels `selection`
// holds, so a view highlights the bins of the neighbourhood whichever way it is selected.
std::vector<uint64_t> neighbourhoodCounts(const Volume& volume, const VoxelSelection& selection,
                                          const VoxelAttributes& attributes, const Histogram2d& histogram);

}  // namespace voltra::anim
