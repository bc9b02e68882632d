// The animated voxels and their attributes (thesis eq. 5.1, Table 5.2; transitions D3, D4):
// the voxels the transfer function shows as splats, restricted by the selection, in voxel
// index order (x fastest), each with its grid coordinates, windowed intensity and gradient
// magnitude. Recomputed when the transfer function, window or selection changes.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/animation_settings.hpp"
#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra::anim {

struct AnimatedVoxel {
  uint32_t index = 0;  // linear voxel index, x fastest
  glm::ivec3 grid{0};
  double intensity = 0.0;  // windowed, in [0, 1]
  double gradient = 0.0;   // |grad f| in windowed units per world unit (D4)
};

struct VoxelAttributes {
  glm::ivec3 dims{0};
  std::vector<AnimatedVoxel> voxels;  // ascending index
  double gradientMax = 0.0;           // the largest gradient magnitude among the animated voxels
};

// Central differences (eq. 4.4) of storage values with clamped neighbours, at voxel `i`,
// per index step; the same stored gradient the splat set and the raycaster use.
glm::dvec3 indexGradient(const Volume& volume, glm::ivec3 i);

// Index-space gradient of storage values -> world gradient in windowed units: A^-T * window
// scale, so anisotropic spacing and sheared directions count as in the raycaster's gradients.
glm::dmat3 gradientToWorld(const Volume& volume, const WindowMap& window);

// The voxels `splatLut` shows (volume/splat_visibility.hpp) and `selection` keeps.
VoxelAttributes computeVoxelAttributes(const Volume& volume, const WindowMap& window, const TransferLut& splatLut,
                                       const VoxelSelection& selection);

// Whether a voxel of `volume` with raw value `raw` lies in `selection` (centre tested).
bool selected(const Volume& volume, const VoxelSelection& selection, glm::ivec3 i, double raw);

}  // namespace voltra::anim
