// The march through a volume with a slot per brick: the page table is read once per brick,
// and the samples inside a brick's occupied run are plain atlas fetches. Skipped samples
// contribute exactly zero, so the walk changes speed, not the image: its oracle is the
// reference's loop over every sample (engine/reference/reference_renderer.cpp, traceRay),
// and tests/gpu/closed_form_test.cpp counts the samples it takes.
#ifndef VOLTRA_LIB_BRICK_WALK_GLSL
#define VOLTRA_LIB_BRICK_WALK_GLSL

#include "shared/raycast_params.h"
#include "lib/blend_modes.glsl"
#include "lib/brick_sampling.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/ray_samples.glsl"
#include "lib/ray_state.glsl"

// A ray through the volume's box: entry point p0 (index space), direction, and the
// inverse direction of its slab tests.
struct MarchRay {
  vec3 p0;
  vec3 direction;
  vec3 inverseDirection;
};

vec3 pointAt(MarchRay ray, float t) { return ray.p0 + t * ray.direction; }

// A hybrid split's crop (kCrop): atlas coordinates clamped to the crop's outermost voxel
// centres, so that reconstruction ends at its faces as at the volume's. `offset` is the
// brick's atlasOffset.
vec3 cropMinimum(RaycastParams params, vec3 offset) { return (params.cropLo + 0.5 + offset) * atlasUnit(); }
vec3 cropMaximum(RaycastParams params, vec3 offset) { return (params.cropHi - 0.5 + offset) * atlasUnit(); }
vec3 cropped(vec3 coord, vec3 minimum, vec3 maximum) { return kCrop ? clamp(coord, minimum, maximum) : coord; }

// One flat loop over batches of samples (kBatch): the cost is the longest ray's batches, not
// the sum over bricks of the longest run in each, as with a loop nested per brick
// (measured: that was 10-30% slower on the bench workload, 32^3 bricks). A lane that has
// used up the samples of its brick looks up bricks in an inner loop until it finds samples
// to take. A loop rather than an `if`: lavapipe leaves a loop as soon as no lane needs it
// but runs an `if`'s body on every iteration under a mask, and empty bricks cost a lookup
// instead of a batch of fetches (measured: 15-20% faster on the frog and brain datasets,
// 70% of their bricks empty; an empty scene 5.4 instead of 9.5 ms; 3% slower on the bench
// workload, whose bricks are all resident). Samples [firstSample, regularCount).
void marchBricks(RaycastParams params, inout RayState state, MarchRay ray, RaySamples s, int firstSample,
                 int regularCount, Lighting lighting) {
  vec3 atlasStep = ray.direction * s.step * atlasUnit();
  int k = firstSample;
  int kEnd = k;   // end of the run of samples to take in the current brick
  int kExit = k;  // first sample past the current brick
  vec3 base = vec3(0.0);
  vec3 cropMin = vec3(0.0), cropMax = vec3(0.0);
  // do-while, not while: lavapipe tests a loop's exit at the bottom, after a body run with
  // an empty mask, so a while loop pays one wasted iteration (a batch of fetches) per ray.
  do {
    while (k >= kEnd && k < regularCount) {
      // The occupied run ended before the brick's exit: the rest is empty.
      if (k < kExit) {
        state.haveFront = false;
        k = kExit;
      }
      vec3 p = pointAt(ray, sampleDistance(s, k));
      ivec3 brick = brickOfPoint(params, p);
      float tBrickExit = brickExit(params, ray.p0, ray.inverseDirection, brick);
      int kPastExit = firstSampleAtOrAfter(s, tBrickExit, regularCount);
      // Rounding can put sample k on the face this brick is left by: its t at or past the
      // exit, its position not. It is then the run's one sample, read from this brick's
      // apron, whatever the occupancy parts say: their clip (in t, like the exit) would
      // drop it, and the walk moves past it. The first sample past the exit is at least one
      // step on.
      bool onExitFace = kPastExit <= k;
      kExit = max(kPastExit, k + 1);
      uvec4 entry = pageEntry(brick);
      int kBegin = k;
      kEnd = min(kExit, regularCount);
      if (kSkipping) {
        if (entry.x == kPageNotResident) {
          if (kMode == kModeIsosurface) crossSkippedBrick(state, entry, sampleDistance(s, k), tBrickExit);
          kEnd = kBegin;
        } else if (kMode == kModeComposite && !onExitFace) {
          vec2 span = occupancySpan(entry, brick, params.brickSize, kOccupancyParts, ray.p0, ray.direction,
                                    ray.inverseDirection);
          kBegin = max(kBegin, firstSampleAtOrAfter(s, span.x, regularCount));
          kEnd = min(kEnd, firstSampleAtOrAfter(s, span.y, regularCount));
        } else if (kMode == kModeMip || kMode == kModeMinip) {
          // A brick whose values cannot beat the extreme so far changes neither the
          // value nor its depth (MIP keeps the first maximum: ties do not replace it).
          float bound = windowValue(params, uintBitsToFloat(kMode == kModeMip ? entry.y : entry.z));
          bool cannotBeat = kMode == kModeMip ? bound <= state.value : bound >= state.value;
          kEnd = cannotBeat ? kBegin : kEnd;
        }
      }
      // Pre-integration: skipped samples break the chain of slabs.
      if (kBegin > k || kEnd <= kBegin) state.haveFront = false;
      vec3 offset = atlasOffset(params, entry, brick, kWholeVolumeAtlas);
      base = (ray.p0 + offset) * atlasUnit();
      if (kCrop) {
        cropMin = cropMinimum(params, offset);
        cropMax = cropMaximum(params, offset);
      }
      // An empty run: go on to the next brick.
      k = kEnd <= kBegin ? kExit : kBegin;
      kEnd = kEnd <= kBegin ? kExit : kEnd;
    }
    if (k >= regularCount) break;
    // A batch of fetches issued together before their results are used (measured: four
    // were 13% faster on lavapipe than one sample per iteration); those past the run are
    // discarded.
    vec3 coord0 = base + (float(k) + s.xi) * atlasStep;
    vec4 batch[kMaxBatch];
    for (int i = 0; i < kBatch; ++i) batch[i] = atlasSample(cropped(coord0 + float(i) * atlasStep, cropMin, cropMax));
    float t0 = sampleDistance(s, k);
    accumulate(params, state, batch[0], cropped(coord0, cropMin, cropMax), pointAt(ray, t0), t0, lighting, 1.0, true,
               false);
    for (int i = 1; i < kBatch; ++i) {
      if (k + i < kEnd) {
        float t = t0 + float(i) * s.step;
        accumulate(params, state, batch[i], cropped(coord0 + float(i) * atlasStep, cropMin, cropMax), pointAt(ray, t),
                   t, lighting, 1.0, true, false);
      }
    }
    k = min(k + kBatch, kEnd);
  } while (k < regularCount && !state.done);
}

// The samples [x, y) of a brick's occupied run along the ray, from sample k in it, as the
// brick-by-brick walk takes them (empty: none); kExit returns the first sample past the brick.
ivec2 brickRun(RaycastParams params, uvec4 entry, ivec3 brick, MarchRay ray, RaySamples s, int k, int regularCount,
               out int kExit) {
  int kPastExit = firstSampleAtOrAfter(s, brickExit(params, ray.p0, ray.inverseDirection, brick), regularCount);
  bool onExitFace = kPastExit <= k;  // see marchBricks
  kExit = max(kPastExit, k + 1);
  ivec2 run = ivec2(k, min(kExit, regularCount));
  if (entry.x == kPageNotResident) return run.yy;
  if (!onExitFace) {
    vec2 span =
        occupancySpan(entry, brick, params.brickSize, kOccupancyParts, ray.p0, ray.direction, ray.inverseDirection);
    run.x = max(run.x, firstSampleAtOrAfter(s, span.x, regularCount));
    run.y = min(run.y, firstSampleAtOrAfter(s, span.y, regularCount));
  }
  return run;
}

// The samples [x, y) of a ray from its first occupied run of a resident brick to the end of
// its last (x >= y: none), by walks over the page table from either end that stop at the
// first such brick: a few lookups per ray instead of one per brick crossed.
ivec2 occupiedSamples(RaycastParams params, MarchRay ray, RaySamples s, int firstSample, int regularCount) {
  ivec2 run = ivec2(regularCount);
  int kExit;
  for (int k = firstSample; k < regularCount; k = kExit) {
    ivec3 brick = brickOfPoint(params, pointAt(ray, sampleDistance(s, k)));
    ivec2 r = brickRun(params, pageEntry(brick), brick, ray, s, k, regularCount, kExit);
    if (r.x < r.y) {
      run = r;
      break;
    }
  }
  // Backwards from the last sample, brick by brick: each starts at its entry sample (at most
  // the sample it was found by, whatever the rounding), so k falls by at least one.
  for (int k = regularCount - 1; k >= run.y;) {
    ivec3 brick = brickOfPoint(params, pointAt(ray, sampleDistance(s, k)));
    vec3 nearFace = vec3(brick + ivec3(lessThan(ray.inverseDirection, vec3(0.0)))) * float(params.brickSize);
    vec3 tNear = (nearFace - ray.p0) * ray.inverseDirection;
    int kEntry = min(firstSampleAtOrAfter(s, max(max(tNear.x, tNear.y), tNear.z), regularCount), k);
    ivec2 r = brickRun(params, pageEntry(brick), brick, ray, s, kEntry, regularCount, kExit);
    if (r.x < r.y) {
      run.y = max(run.y, r.y);
      break;
    }
    k = kEntry - 1;
  }
  return run;
}

#endif
