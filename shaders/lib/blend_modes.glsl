// How each blend mode folds a sample into the ray and what the ray shows at its end:
// composite (front to back, early termination), MIP and MinIP (the extreme, then
// classified), average and additive (the mean and the integral, then classified) and
// isosurface (the first crossing of the iso value, refined and shaded in isosurface.glsl).
// C++ twin: engine/reference/blend_modes.cpp (accumulate, finishRay).
#ifndef VOLTRA_LIB_BLEND_MODES_GLSL
#define VOLTRA_LIB_BLEND_MODES_GLSL

#include "shared/raycast_params.h"
#include "lib/classification.glsl"
#include "lib/classified_sample.glsl"
#include "lib/compositing.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/layer_insertion.glsl"
#include "lib/ray_state.glsl"

// The sample at ray distance t (from the box entry), index-space point p, folds into the ray state. `fullStep`
// is a compile-time true for the regular samples. `constantSlab` (pre-integration only):
// the head or tail piece of a ray, of this sample's value.
void accumulate(RaycastParams params, inout RayState state, vec4 atlasValue, vec3 coord, vec3 p, float t,
                Lighting lighting, float lengthRatio, bool fullStep, bool constantSlab) {
  if (kMode == kModeComposite) {
    // Once terminated, later samples of an unrolled batch change nothing.
    float live = state.done ? 0.0 : 1.0;
    state.samples += constantSlab ? 0.0 : live;
    vec2 terms;
    vec4 c = classifiedSample(params, atlasValue, coord, lighting, lengthRatio, fullStep,
                              Slab(state.front, state.frontTerms, constantSlab), p, terms);
    if (kPreintegrated) {
      // A slab whose front was skipped lies in empty space (see SkipRule::kPreintegrated).
      c *= constantSlab || state.haveFront ? 1.0 : 0.0;
      state.front = windowValue(params, atlasValue.r);
      state.frontTerms = terms;
      state.haveFront = true;
    }
    if (kGeometryLayer) insertLayerBefore(state, t);
    compositeOver(state.color, live * c);
    bool terminated = kEarlyTermination && !state.done && state.color.a >= params.earlyTermination;
    state.depth = terminated ? t : state.depth;
    state.done = state.done || terminated;
  } else if (kMode == kModeMip || kMode == kModeMinip) {
    state.samples += 1.0;
    float w = windowValue(params, atlasValue.r);
    bool better = kMode == kModeMip ? w > state.value : w < state.value;
    state.depth = better ? t : state.depth;
    state.value = better ? w : state.value;
  } else if (kMode == kModeAverage || kMode == kModeAdditive) {
    state.samples += 1.0;
    state.value += windowValue(params, atlasValue.r) * (fullStep ? 1.0 : lengthRatio);
  } else if (kMode == kModeIsosurface) {
    if (state.done) return;
    state.samples += 1.0;
    bool above = windowValue(params, atlasValue.r) >= params.isoValue;
    if (state.haveSide && above != state.above) {
      state.done = true;
      state.tHit = t;
    } else {
      state.above = above;
      state.haveSide = true;
      state.tSide = t;
    }
  }
}

// Isosurface: a skipped brick is a run of samples all on one side, recorded in its page entry.
void crossSkippedBrick(inout RayState state, uvec4 entry, float tEnterBrick, float tExitBrick) {
  bool above = (entry.w & kPageAboveIso) != 0u;
  if (state.haveSide && above != state.above) {
    state.done = true;
    state.tHit = tEnterBrick;
  } else {
    state.above = above;
    state.haveSide = true;
    state.tSide = tExitBrick;
  }
}

// What the ray shows once its samples are taken, for the modes that classify at the end:
// MIP and MinIP classify their extreme, average and additive their mean or integral over
// the ray's length `rayLength` in the box (whose exit sets their depth). Composite rays
// keep a depth only where they terminated. Isosurface hits are shaded by the caller.
void finishRay(RaycastParams params, inout RayState state, float rayLength, float tExit) {
  if (kMode == kModeComposite) {
    if (!kEarlyTermination || !state.done) state.depth = infinity();
  } else if (kMode == kModeMip || kMode == kModeMinip) {
    bool sampled = kMode == kModeMip ? state.value >= 0.0 : state.value <= 1.0;
    vec4 c = transferTable(clamp(state.value, 0.0, 1.0));
    state.color = sampled ? vec4(c.rgb * c.a, c.a) : vec4(0.0);
  } else if (kMode == kModeAverage || kMode == kModeAdditive) {
    // average: mean windowed value over the ray; additive: integral per voxel length.
    float integral = kMode == kModeAverage ? state.value * params.stepWorld / rayLength
                                           : state.value * params.stepWorld / params.voxelUnit;
    vec4 c = transferTable(clamp(integral, 0.0, 1.0));
    state.color = vec4(c.rgb * c.a, c.a);
    state.depth = tExit;
  }
}

#endif
