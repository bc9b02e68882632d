// The samples at a ray's two ends, outside the marches: the head piece before the first
// sample (pre-integration: a constant slab of that sample's value) and the last sample, of
// a segment shorter than a step (pre-integrated: the slab from the previous sample, longer
// than the segment, then the tail piece). C++ twin: engine/reference/reference_renderer.cpp
// (traceRay, the same two ends).
#ifndef VOLTRA_LIB_RAY_ENDS_GLSL
#define VOLTRA_LIB_RAY_ENDS_GLSL

#include "shared/raycast_params.h"
#include "lib/blend_modes.glsl"
#include "lib/brick_walk.glsl"
#include "lib/point_sample.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/ray_samples.glsl"
#include "lib/ray_state.glsl"

// Pre-integration's head piece; returns the index of the first regular sample.
int accumulateHead(RaycastParams params, inout RayState state, MarchRay ray, RaySamples s, Lighting lighting) {
  if (!kSlabs) return 0;
  float tFirst = s.segmentCount > 1 ? s.xi * s.step : s.tLast;
  PointSample first = sampleAtPoint(params, pointAt(ray, tFirst));
  if (first.resident || !kSkipping) {
    accumulate(params, state, first.value, first.coord, pointAt(ray, tFirst), tFirst, lighting, tFirst / s.step, false,
               true);
    state.samples += 1.0;
  }
  return 1;
}

void accumulateLast(RaycastParams params, inout RayState state, MarchRay ray, RaySamples s, Lighting lighting) {
  if (state.done) return;
  PointSample last = sampleAtPoint(params, pointAt(ray, s.tLast));
  if (last.resident || !kSkipping) {
    if (!kPreintegrated || s.segmentCount > 1) {
      float ratio = kPreintegrated ? 1.0 - s.xi + s.xi * s.lastLength / s.step : s.lastLength / s.step;
      accumulate(params, state, last.value, last.coord, pointAt(ray, s.tLast), s.tLast, lighting, ratio, false, false);
    }
    if (kSlabs) {
      accumulate(params, state, last.value, last.coord, pointAt(ray, s.tLast), s.tLast, lighting,
                 (1.0 - s.xi) * s.lastLength / s.step, false, true);
    }
  } else if (kMode == kModeIsosurface) {
    crossSkippedBrick(state, last.entry, s.tLast, s.tLast);
  }
}

#endif
