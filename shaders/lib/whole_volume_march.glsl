// The march through a whole-volume atlas slot: every sample between a ray's first and last
// occupied runs (found by occupiedSamples) is a plain fetch, with no page lookup and no batch
// cut short at a brick face. Samples in empty space between contribute nothing (zero
// opacity), so the image is the brick walk's; the loop is the frame's hot path, and without
// the walk's inner loop and lookups it runs 25-30% faster on the bench workload
// (docs/rendering.md, "Atlas slots"). Oracle: as the brick walk's (lib/brick_walk.glsl).
#ifndef VOLTRA_LIB_WHOLE_VOLUME_MARCH_GLSL
#define VOLTRA_LIB_WHOLE_VOLUME_MARCH_GLSL

#include "shared/raycast_params.h"
#include "lib/blend_modes.glsl"
#include "lib/brick_walk.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/ray_samples.glsl"
#include "lib/ray_state.glsl"

void marchWholeVolume(RaycastParams params, inout RayState state, MarchRay ray, RaySamples s, int firstSample,
                      int regularCount, Lighting lighting) {
  ivec2 run = kSkipping ? occupiedSamples(params, ray, s, firstSample, regularCount) : ivec2(firstSample, regularCount);
  if (run.x >= run.y) return;
  // Pre-integration: skipped samples break the chain of slabs.
  if (run.x > firstSample) state.haveFront = false;
  vec3 atlasStep = ray.direction * s.step * atlasUnit();
  vec3 base = (ray.p0 + params.apron) * atlasUnit();
  vec3 cropMin = cropMinimum(params, vec3(params.apron)), cropMax = cropMaximum(params, vec3(params.apron));
  int k = run.x;
  do {
    vec3 coord0 = base + (float(k) + s.xi) * atlasStep;
    vec4 batch[kMaxBatch];
    for (int i = 0; i < kBatch; ++i) batch[i] = atlasSample(cropped(coord0 + float(i) * atlasStep, cropMin, cropMax));
    float t0 = sampleDistance(s, k);
    accumulate(params, state, batch[0], cropped(coord0, cropMin, cropMax), pointAt(ray, t0), t0, lighting, 1.0, true,
               false);
    for (int i = 1; i < kBatch; ++i) {
      if (k + i < run.y) {
        float t = t0 + float(i) * s.step;
        accumulate(params, state, batch[i], cropped(coord0 + float(i) * atlasStep, cropMin, cropMax), pointAt(ray, t),
                   t, lighting, 1.0, true, false);
      }
    }
    k = min(k + kBatch, run.y);
  } while (k < run.y && !state.done);
}

#endif
