// C++ twin of shaders/lib/highlight.glsl and of the raycaster's read of the neighbourhood's
// mask (shaders/raycast.comp, highlightMask; the splats' texelFetch is the nearest case):
// the mask's share at an index-space point, reconstructed as the volume is, and the tint.
#pragma once

#include <glm/glm.hpp>

#include "scene/animation_settings.hpp"
#include "scene/scene_enums.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra::reference {

// The neighbourhood a reference image tints (trajectories.highlight).
struct ReferenceHighlight {
  VoxelMask mask;
  NeighbourhoodHighlight tint;
};

// Nearest: the mask at the voxel holding p; trilinear: over the voxel centres at i + 1/2.
// 0 outside the mask's box.
double highlightWeight(const VoxelMask& mask, glm::dvec3 p, Interpolation interpolation);

glm::dvec3 highlightedColor(glm::dvec3 color, glm::dvec3 highlight, double strength, double h);

}  // namespace voltra::reference
