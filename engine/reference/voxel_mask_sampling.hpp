// C++ twin of shaders/lib/voxel_mask.glsl and of the raycaster's reads of a VoxelMask
// (shaders/raycast.comp: highlightMask, selectionMask; the splats' texelFetch is the nearest
// case): the mask at an index-space point, reconstructed as the volume is.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene_enums.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra::reference {

// Nearest: the mask at the voxel holding p; trilinear: over the voxel centres at i + 1/2.
// 0 outside the mask's box.
double maskWeight(const VoxelMask& mask, glm::dvec3 p, Interpolation interpolation);

}  // namespace voltra::reference
