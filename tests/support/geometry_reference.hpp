// Test helpers for the graphics side: the device's point rules as the CPU reference takes
// them, and the CPU image of a scene with splats (the layer inserted into the raycast, or
// over the background where nothing is raycast).
#pragma once

#include "gpu/context.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/splat_reference.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::test {

reference::PointRules devicePointRules(const gpu::Context& context);

// The voxels of the scene's splat region whose opacity per voxel unit is above zero (counted
// here, independently of plan/splat_set).
std::size_t splattedVoxelCount(const Scene& scene, const Volume& volume);

// The reference image of a scene of any render_mode with compositing "in_ray".
reference::ReferenceImage geometryReference(const Scene& scene, const Volume& volume,
                                            const reference::PointRules& rules);

}  // namespace voltra::test
