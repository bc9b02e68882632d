// C++ twin of shaders/lib/blend_modes.glsl: how each blend mode folds a sample into the ray
// and what the ray shows at its end.
#pragma once

#include <glm/glm.hpp>

#include "reference/layer_insertion.hpp"
#include "reference/ray_state.hpp"
#include "reference/trace_context.hpp"

namespace voltra::reference {

// The sample at p, ray distance t from the box entry, of a segment `ratio` steps long.
// `constantSlab` (pre-integration): the head or tail piece of a ray.
// `layer`: the geometry layer the ray inserts before a composite sample behind it.
void accumulate(const TraceContext& context, RayState& state, LayerState& layer, glm::dvec3 p, double t,
                glm::dvec3 view, double ratio, bool constantSlab);

// MIP and MinIP classify their extreme, average and additive their mean or integral over
// the ray's length in the box (whose exit sets their depth); composite rays keep a depth
// only where they terminated. Isosurface hits are shaded by the caller (isosurface.hpp).
void finishRay(const TraceContext& context, RayState& state, double rayLength, double tExit);

}  // namespace voltra::reference
