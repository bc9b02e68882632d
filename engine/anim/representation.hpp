// Where each animated voxel sits in a representation, in the representation's local frame,
// and each frame's placement in the world as a 4x4 matrix. The volume's local coordinates
// are index coordinates (the voxel's centre at grid + 1/2), placed by the volume's own
// geometry. A histogram's local frame is the unit square [0, 1]^2 at z = 0: x = the bin's
// centre along the attribute, y = the bar height (1D, D2) or the gradient bin's centre (2D);
// local +z is its normal (the lift of D5). Histograms are placed beside the volume unless
// the scene gives a matrix.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "anim/histogram.hpp"
#include "anim/voxel_attributes.hpp"
#include "scene/animation_settings.hpp"
#include "scene/placement.hpp"
#include "volume/volume.hpp"

namespace voltra::anim {

// Local position of every animated voxel (in voxel order) in `representation`.
struct RepresentationInputs {
  const VoxelAttributes* attributes = nullptr;
  const Histogram1d* intensity = nullptr;  // for histogram_intensity
  const Histogram1d* gradient = nullptr;   // for histogram_gradient
  const Histogram2d* joint = nullptr;      // for histogram2d
  HistogramScale scale = HistogramScale::kLog;
};
std::vector<glm::dvec3> localPositions(Representation representation, const RepresentationInputs& inputs);

}  // namespace voltra::anim
