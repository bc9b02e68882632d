// C++ twin of shaders/lib/highlight.glsl: the tint of the trajectories' neighbourhood, its
// share at a point read with reference/voxel_mask_sampling.hpp.
#pragma once

#include <glm/glm.hpp>

#include "scene/animation_settings.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra::reference {

// The neighbourhood a reference image tints (trajectories.highlight).
struct ReferenceHighlight {
  VoxelMask mask;
  NeighbourhoodHighlight tint;
};

glm::dvec3 highlightedColor(glm::dvec3 color, glm::dvec3 highlight, double strength, double h);

}  // namespace voltra::reference
