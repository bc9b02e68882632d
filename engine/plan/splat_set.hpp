// The voxels a scene draws as splats, decided on the CPU from the scene, the volume and its
// classification, and the raycaster's share of a hybrid split: each voxel is drawn by exactly
// one of the two. Rebuilt when the classification changes, never per frame.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "plan/classification_tables.hpp"
#include "scene/scene.hpp"
#include "shared/geometry_params.h"
#include "volume/volume.hpp"

namespace voltra {

struct SplatSet {
  std::vector<shader::SplatRecord> splats;  // in voxel index order
};

// The splat region's voxels (all for render_mode "splats", those below the hybrid plane for
// "hybrid") whose opacity per voxel unit, read from `tables.splatLut` as the splat shader
// reads it, is above zero. Empty for render_mode "raycast".
SplatSet buildSplatSet(const Scene& scene, const Volume& volume, const ClassificationTables& tables);

// The box the raycaster renders, in index space: the whole volume, or for a hybrid split the
// part at and above the plane (its reconstruction clamped to it).
struct CropBox {
  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
  bool cropped = false;  // smaller than the volume
};
CropBox raycastCrop(const Scene& scene, glm::ivec3 volumeDims);

}  // namespace voltra
