#version 460
#extension GL_GOOGLE_include_directive : require
// Direct volume raycaster: one invocation per pixel, front to back through the bricked
// volume. Samples sit at t_k = (k + xi) * step from the box entry (xi = 0.5, or a
// per-pixel jitter); the last segment of a ray is shorter and its opacity corrected.
// Rays walk brick by brick: the page table is read once per brick, and the samples
// inside a brick are plain atlas fetches. Everything a scene does not use is removed by
// specialization constants before the driver compiles (see engine/render/raycast_pass.cpp).

#include "shared/raycast_params.h"
#include "lib/hash.glsl"
#include "lib/ray.glsl"
#include "lib/brick_sampling.glsl"
#include "lib/classification.glsl"
#include "lib/gradient.glsl"
#include "lib/shading.glsl"
#include "lib/compositing.glsl"

layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;

layout(constant_id = kSpecMode) const int kMode = kModeComposite;
layout(constant_id = kSpecShading) const bool kShading = false;
layout(constant_id = kSpecGradientSource) const int kGradientSource = kGradientNone;
layout(constant_id = kSpecJitter) const bool kJitter = false;
layout(constant_id = kSpecSkipping) const bool kSkipping = true;
layout(constant_id = kSpecClassification) const int kClassification = kClassificationPost;
layout(constant_id = kSpecGradientOpacity) const bool kGradientOpacity = false;
layout(constant_id = kSpecPerspective) const bool kPerspective = false;
layout(constant_id = kSpecHeadlight) const bool kHeadlight = true;
layout(constant_id = kSpecEarlyTermination) const bool kEarlyTermination = true;
layout(constant_id = kSpecExactTransfer) const bool kExactTransfer = false;
layout(constant_id = kSpecAlphaRamps) const int kAlphaRamps = 0;
layout(constant_id = kSpecColorRamps) const int kColorRamps = 0;
layout(constant_id = kSpecStepExponent) const int kStepExponent = 0;
layout(constant_id = kSpecShininessPower) const int kShininessPower = 0;
layout(constant_id = kSpecOccupancyParts) const bool kOccupancyParts = true;
layout(constant_id = kSpecCornerBits) const int kCornerBits = 0;
layout(constant_id = kSpecWholeVolumeAtlas) const bool kWholeVolumeAtlas = false;
const bool kCornerAtlas = kCornerBits != 0;

layout(binding = kBindingParams, std140) uniform Params { RaycastParams params; };
layout(binding = kBindingAtlas) uniform sampler3D atlas;
// A storage buffer indexed by brick: no image layout to track, and the per-brick walk's
// frames measured the same as with the storage image it replaced (148-152 against 146-186
// ms, bench unshaded, 32^3 bricks, a slot each).
layout(binding = kBindingPageTable, std430) readonly buffer PageTable { uvec4 pages[]; };
layout(binding = kBindingTransferLut) uniform sampler1D transferLut;
layout(binding = kBindingColor, rgba32f) uniform writeonly image2D colorImage;
layout(binding = kBindingRayInfo, rg32f) uniform writeonly image2D rayInfoImage;
layout(binding = kBindingGradientAtlas) uniform sampler3D gradientAtlas;
layout(binding = kBindingPreintegrationTable) uniform sampler2D preintegrationTable;
layout(binding = kBindingTiles, std430) readonly buffer Tiles { uint tiles[]; };
// Storage images, not samplers: lavapipe's texelFetch looks up the mip level's offsets
// lane by lane, an image load does not (measured: the bench's unshaded frame 6% faster).
layout(binding = kBindingCornerAtlas8, rgba16ui) uniform readonly uimage3D cornerAtlas8;
layout(binding = kBindingCornerAtlas16, rgba32ui) uniform readonly uimage3D cornerAtlas16;

uvec4 pageEntry(ivec3 brick) { return pages[brick.x + params.brickGrid.x * (brick.y + params.brickGrid.y * brick.z)]; }

const int kBisectionSteps = 12;
const bool kNeedsGradient = kShading || kGradientOpacity;
const bool kPreclassified = kClassification == kClassificationPre;
const bool kPreintegrated = kClassification == kClassificationPreintegrated;
// Samples fetched together before their results are used. Eight when a sample is one
// value (measured on the bench's unshaded frame: about 5% faster than four); four when it
// is four channels with shading or a slab's state (eight made the bench's shaded frame
// 30-40% slower).
const int kMaxBatch = 8;
const int kBatch = kNeedsGradient || kPreclassified || kPreintegrated ? 4 : kMaxBatch;

struct RayState {
  vec4 color;       // premultiplied, composite and isosurface
  float value;      // MIP/MinIP extreme, average/additive sum (in steps)
  float depth;      // termination distance from the ray origin (world units)
  float samples;
  bool done;
  // isosurface: side of the last sample and where it was
  bool above;
  bool haveSide;
  float tSide;
  float tHit;
  // pre-integration: the windowed value and shading terms at the front of the next slab
  float front;
  vec2 frontTerms;
  bool haveFront;
};

// Each workgroup runs one tile of the list (the tiles whose rays can meet contributing
// bricks; the others were cleared to the background). The dispatch is 2D only when the
// list is longer than a dispatch row; groups past its end fall outside the image.
uvec2 tileOrigin() {
  uint index = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uint count = uint(params.imageSize.z);
  uint packed = tiles[min(index, max(count, 1u) - 1u)];
  uvec2 tile = index < count ? uvec2(packed & 0xffffu, packed >> 16u) : uvec2(0xffffu);
  return tile * gl_WorkGroupSize.xy;
}

// Lanes of a subgroup of 8 take 2x4 pixel blocks: rays that close together cross brick
// faces at nearly the same sample, which keeps the per-brick loops of a subgroup aligned
// (measured: +24% instead of +44% over an unbricked loop on lavapipe, 32^3 bricks).
ivec2 pixelOfInvocation() {
  uvec2 tile = gl_WorkGroupSize.xy;
  if (tile.x % 2u != 0u || tile.y % 4u != 0u) return ivec2(tileOrigin() + gl_LocalInvocationID.xy);
  uint index = gl_LocalInvocationIndex;
  uint block = index / 8u;
  uint lane = index % 8u;
  uint blocksPerRow = tile.x / 2u;
  uvec2 local = uvec2((block % blocksPerRow) * 2u + lane % 2u, (block / blocksPerRow) * 4u + lane / 2u);
  return ivec2(tileOrigin() + local);
}

vec3 inverseAtlasSize() { return params.atlasInvSize.xyz; }

// Atlas coordinates are normalized for the sampler, texels for the corner atlas's fetches.
vec3 atlasUnit() { return kCornerAtlas ? vec3(1.0) : inverseAtlasSize(); }

// The reconstructed atlas texel at `coord` (in atlasUnit()): value in r, and for four-channel
// atlases the stored gradient or the pre-classified colour.
vec4 sampleAtlas(vec3 coord) {
  if (kCornerAtlas) {
    vec3 f;
    ivec3 cell = cornerCell(coord, f);
    uvec4 corners = kCornerBits == 8 ? imageLoad(cornerAtlas8, cell) : imageLoad(cornerAtlas16, cell);
    return vec4(cornersTrilinear(corners, f, kCornerBits), 0.0, 0.0, 0.0);
  }
  return textureLod(atlas, coord, 0.0);
}

// Gradient (stored units per voxel) at an atlas coordinate in atlasUnit(). From a corner
// atlas the on-the-fly differences are gradientOnTheFly's (lib/gradient.glsl), one texel
// being one voxel.
vec3 sampleGradient(vec4 atlasSample, vec3 coord) {
  if (kGradientSource == kGradientStored) {
    vec4 source = kPreclassified ? textureLod(gradientAtlas, coord, 0.0) : atlasSample;
    return decodeStoredGradient(params, source.gba);
  }
  if (kGradientSource == kGradientOnTheFly && kCornerAtlas) {
    // Central differences of the reconstructed field one voxel (texel) on either side.
    float dx = sampleAtlas(coord + vec3(1.0, 0.0, 0.0)).r - sampleAtlas(coord - vec3(1.0, 0.0, 0.0)).r;
    float dy = sampleAtlas(coord + vec3(0.0, 1.0, 0.0)).r - sampleAtlas(coord - vec3(0.0, 1.0, 0.0)).r;
    float dz = sampleAtlas(coord + vec3(0.0, 0.0, 1.0)).r - sampleAtlas(coord - vec3(0.0, 0.0, 1.0)).r;
    return 0.5 * vec3(dx, dy, dz);
  }
  if (kGradientSource == kGradientOnTheFly) {
    return kPreclassified ? gradientOnTheFly(gradientAtlas, coord, inverseAtlasSize())
                          : gradientOnTheFly(atlas, coord, inverseAtlasSize());
  }
  return vec3(0.0);
}

// View, light and halfway vectors are constant along a ray (orthographic or not, the
// view vector is the ray's): computed once per ray.
struct Lighting {
  vec3 view;
  vec3 light;
  vec3 halfway;
};

Lighting rayLighting(vec3 view) {
  Lighting lighting;
  lighting.view = view;
  lighting.light = kHeadlight ? view : params.lightWorld.xyz;
  lighting.halfway = halfwayVector(lighting.view, lighting.light);
  return lighting;
}

// Classified, shaded sample for compositing: premultiplied colour and opacity of a
// segment `lengthRatio` steps long. Pre-integrated: of the slab from `front` to this
// sample (a constant slab when `constantSlab`), shaded with the mean of the shading terms
// at its two ends (`frontTerms` and this sample's): the trapezoid rule, second order in
// the step like the midpoint rule of post-classification, where the terms of one end
// alone would be first order. `terms` returns this sample's.
vec4 classifiedSample(vec4 atlasSample, vec3 coord, Lighting lighting, float lengthRatio, bool fullStep, float front,
                      vec2 frontTerms, bool constantSlab, out vec2 terms) {
  vec3 g = kNeedsGradient ? sampleGradient(atlasSample, coord) : vec3(0.0);
  vec3 gWorld = kNeedsGradient ? gradientToWorld(params, g) : vec3(0.0);
  terms = vec2(1.0, 0.0);
  if (kShading) {
    terms = blinnPhongTerms(gWorld, length(g) > kZeroGradient, lighting.view, lighting.light, lighting.halfway,
                            params.shading, kShininessPower);
  }
  vec4 premultiplied;
  if (kPreclassified) {
    premultiplied = atlasSample;  // (c alpha_step, alpha_step) interpolated
    if (kShading) premultiplied.rgb = shadePremultiplied(premultiplied.rgb, premultiplied.a, terms);
  } else if (kPreintegrated) {
    float back = windowValue(params, atlasSample.r);
    premultiplied = lookupSlab(params, preintegrationTable, constantSlab ? back : front, back);
    vec2 slabTerms = constantSlab ? terms : 0.5 * (frontTerms + terms);
    if (kShading) premultiplied.rgb = shadePremultiplied(premultiplied.rgb, premultiplied.a, slabTerms);
  } else {
    float w = windowValue(params, atlasSample.r);
    vec4 c = kExactTransfer ? classifyExact(params, w, kAlphaRamps, kColorRamps, kStepExponent)
                            : lookupTransfer(params, transferLut, w);
    vec3 color = kShading ? shadeColor(c.rgb, terms) : c.rgb;
    premultiplied = vec4(color * c.a, c.a);
  }
  if (kGradientOpacity || !fullStep) {
    // Both rescale the extinction of the step: alpha' = 1 - (1 - alpha)^ratio, where
    // gradient-magnitude modulation contributes ratio m = clamp(|grad| scale, 0, 1).
    float ratio = fullStep ? 1.0 : lengthRatio;
    if (kGradientOpacity) ratio *= clamp(length(gWorld) * params.window.x * params.modulation.x, 0.0, 1.0);
    float alpha = opacityForLength(premultiplied.a, ratio);
    float scale = premultiplied.a > 0.0 ? alpha / premultiplied.a : 0.0;
    premultiplied = vec4(premultiplied.rgb * scale, alpha);
  }
  return premultiplied;
}

// The sample at ray distance t (relative to the entry) folds into the ray state.
// `fullStep` is a compile-time true for the regular samples. `constantSlab`
// (pre-integration only): the head or tail piece of a ray, of this sample's value.
void accumulate(inout RayState state, vec4 atlasSample, vec3 coord, float t, Lighting lighting, float lengthRatio,
                bool fullStep, bool constantSlab) {
  if (kMode == kModeComposite) {
    // Once terminated, later samples of an unrolled batch change nothing.
    float live = state.done ? 0.0 : 1.0;
    state.samples += constantSlab ? 0.0 : live;
    vec2 terms;
    vec4 c = classifiedSample(atlasSample, coord, lighting, lengthRatio, fullStep, state.front, state.frontTerms,
                              constantSlab, terms);
    if (kPreintegrated) {
      // A slab whose front was skipped lies in empty space (see SkipRule::kPreintegrated).
      c *= constantSlab || state.haveFront ? 1.0 : 0.0;
      state.front = windowValue(params, atlasSample.r);
      state.frontTerms = terms;
      state.haveFront = true;
    }
    float transmittance = (1.0 - state.color.a) * live;
    state.color += transmittance * c;
    bool terminated = kEarlyTermination && !state.done && state.color.a >= params.sampling.z;
    state.depth = terminated ? t : state.depth;
    state.done = state.done || terminated;
  } else if (kMode == kModeMip || kMode == kModeMinip) {
    state.samples += 1.0;
    float w = windowValue(params, atlasSample.r);
    bool better = kMode == kModeMip ? w > state.value : w < state.value;
    state.depth = better ? t : state.depth;
    state.value = better ? w : state.value;
  } else if (kMode == kModeAverage || kMode == kModeAdditive) {
    state.samples += 1.0;
    state.value += windowValue(params, atlasSample.r) * (fullStep ? 1.0 : lengthRatio);
  } else if (kMode == kModeIsosurface) {
    if (state.done) return;
    state.samples += 1.0;
    bool above = windowValue(params, atlasSample.r) >= params.sampling.w;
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

// One point anywhere in the volume: page table, then atlas. False for a skipped brick.
bool fetchAt(vec3 p, out vec4 atlasSample, out vec3 coord, out uvec4 entry) {
  ivec3 brick = brickOfPoint(params, p);
  entry = pageEntry(brick);
  coord = (p + atlasOffset(params, entry, brick, kWholeVolumeAtlas)) * atlasUnit();
  atlasSample = sampleAtlas(coord);
  return entry.x != kPageNotResident;
}

// Isosurface: is the windowed value at p at or above the iso value? Skipped bricks lie
// entirely on one side, recorded in their page entry.
bool aboveIso(vec3 p) {
  vec4 s;
  vec3 coord;
  uvec4 entry;
  if (!fetchAt(p, s, coord, entry)) return (entry.w & kPageAboveIso) != 0u;
  return windowValue(params, s.r) >= params.sampling.w;
}

// A skipped brick in isosurface mode is a run of samples all on one side.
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

// Index of the first sample at or after ray distance t, clamped to [0, count] before the
// float becomes an int (t may be +-1e30 for rays parallel to a face).
int firstSampleAtOrAfter(float t, float step, float xi, int count) {
  return int(clamp(ceil(t / step - xi), 0.0, float(count)));
}

// One flat loop over batches of samples (kBatch): the cost is the longest ray's batches, not
// the sum over bricks of the longest run in each, as with a loop nested per brick
// (measured: that was 10-30% slower on the bench workload, 32^3 bricks). A lane that has
// used up the samples of its brick looks up bricks in an inner loop until it finds samples
// to take. A loop rather than an `if`: lavapipe leaves a loop as soon as no lane needs it
// but runs an `if`'s body on every iteration under a mask, and empty bricks cost a lookup
// instead of a batch of fetches (measured: 15-20% faster on the frog and brain datasets,
// 70% of their bricks empty; an empty scene 5.4 instead of 9.5 ms; 3% slower on the bench
// workload, whose bricks are all resident).
void marchRegularSamples(inout RayState state, vec3 p0, vec3 direction, vec3 inverseDirection, float step,
                         float xi, int firstSample, int regularCount, Lighting lighting) {
  vec3 atlasStep = direction * step * atlasUnit();
  int k = firstSample;
  int kEnd = k;   // end of the run of samples to take in the current brick
  int kExit = k;  // first sample past the current brick
  vec3 base = vec3(0.0);
  // do-while, not while: lavapipe tests a loop's exit at the bottom, after a body run with
  // an empty mask, so a while loop pays one wasted iteration (a batch of fetches) per ray.
  do {
    while (k >= kEnd && k < regularCount) {
      // The occupied run ended before the brick's exit: the rest is empty.
      if (k < kExit) {
        state.haveFront = false;
        k = kExit;
      }
      vec3 p = p0 + ((float(k) + xi) * step) * direction;
      ivec3 brick = brickOfPoint(params, p);
      float tBrickExit = brickExit(params, p0, inverseDirection, brick);
      int kPastExit = firstSampleAtOrAfter(tBrickExit, step, xi, regularCount);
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
          if (kMode == kModeIsosurface) crossSkippedBrick(state, entry, (float(k) + xi) * step, tBrickExit);
          kEnd = kBegin;
        } else if (kMode == kModeComposite && !onExitFace) {
          vec2 span = occupancySpan(entry, brick, params.brickGrid.w, kOccupancyParts, p0, direction, inverseDirection);
          kBegin = max(kBegin, firstSampleAtOrAfter(span.x, step, xi, regularCount));
          kEnd = min(kEnd, firstSampleAtOrAfter(span.y, step, xi, regularCount));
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
      base = (p0 + atlasOffset(params, entry, brick, kWholeVolumeAtlas)) * atlasUnit();
      // An empty run: go on to the next brick.
      k = kEnd <= kBegin ? kExit : kBegin;
      kEnd = kEnd <= kBegin ? kExit : kEnd;
    }
    if (k >= regularCount) break;
    // A batch of fetches issued together before their results are used (measured: four
    // were 13% faster on lavapipe than one sample per iteration); those past the run are
    // discarded.
    vec3 coord0 = base + (float(k) + xi) * atlasStep;
    vec4 s[kMaxBatch];
    for (int i = 0; i < kBatch; ++i) s[i] = sampleAtlas(coord0 + float(i) * atlasStep);
    float t0 = (float(k) + xi) * step;
    accumulate(state, s[0], coord0, t0, lighting, 1.0, true, false);
    for (int i = 1; i < kBatch; ++i) {
      if (k + i < kEnd) accumulate(state, s[i], coord0 + float(i) * atlasStep, t0 + float(i) * step, lighting, 1.0, true, false);
    }
    k = min(k + kBatch, kEnd);
  } while (k < regularCount && !state.done);
}

// The samples [x, y) of a brick's occupied run along the ray, from sample k in it, as the
// brick-by-brick walk takes them (empty: none); kExit returns the first sample past the brick.
ivec2 brickRun(uvec4 entry, ivec3 brick, vec3 p0, vec3 direction, vec3 inverseDirection, float step, float xi, int k,
               int regularCount, out int kExit) {
  int kPastExit = firstSampleAtOrAfter(brickExit(params, p0, inverseDirection, brick), step, xi, regularCount);
  bool onExitFace = kPastExit <= k;  // see marchRegularSamples
  kExit = max(kPastExit, k + 1);
  ivec2 run = ivec2(k, min(kExit, regularCount));
  if (entry.x == kPageNotResident) return run.yy;
  if (!onExitFace) {
    vec2 span = occupancySpan(entry, brick, params.brickGrid.w, kOccupancyParts, p0, direction, inverseDirection);
    run.x = max(run.x, firstSampleAtOrAfter(span.x, step, xi, regularCount));
    run.y = min(run.y, firstSampleAtOrAfter(span.y, step, xi, regularCount));
  }
  return run;
}

// The samples [x, y) of a ray from its first occupied run of a resident brick to the end of
// its last (x >= y: none), by walks over the page table from either end that stop at the
// first such brick: a few lookups per ray instead of one per brick crossed.
ivec2 occupiedSamples(vec3 p0, vec3 direction, vec3 inverseDirection, float step, float xi, int firstSample,
                      int regularCount) {
  ivec2 run = ivec2(regularCount);
  int kExit;
  for (int k = firstSample; k < regularCount; k = kExit) {
    ivec3 brick = brickOfPoint(params, p0 + ((float(k) + xi) * step) * direction);
    ivec2 r = brickRun(pageEntry(brick), brick, p0, direction, inverseDirection, step, xi, k, regularCount, kExit);
    if (r.x < r.y) {
      run = r;
      break;
    }
  }
  // Backwards from the last sample, brick by brick: each starts at its entry sample (at most
  // the sample it was found by, whatever the rounding), so k falls by at least one.
  for (int k = regularCount - 1; k >= run.y;) {
    ivec3 brick = brickOfPoint(params, p0 + ((float(k) + xi) * step) * direction);
    vec3 nearFace = vec3(brick + ivec3(lessThan(inverseDirection, vec3(0.0)))) * float(params.brickGrid.w);
    vec3 tNear = (nearFace - p0) * inverseDirection;
    int kEntry = min(firstSampleAtOrAfter(max(max(tNear.x, tNear.y), tNear.z), step, xi, regularCount), k);
    ivec2 r = brickRun(pageEntry(brick), brick, p0, direction, inverseDirection, step, xi, kEntry, regularCount, kExit);
    if (r.x < r.y) {
      run.y = max(run.y, r.y);
      break;
    }
    k = kEntry - 1;
  }
  return run;
}

// The regular samples through a whole-volume atlas: every sample between the first and the
// last occupied run is a plain fetch, with no page lookup and no batch cut short at a brick
// face. Samples in empty space between contribute nothing (zero opacity), so the image is
// the brick walk's; the loop is the frame's hot path, and without the walk's inner loop and
// lookups it runs 25-30% faster on the bench workload (README, "Atlas layout").
void marchWholeVolume(inout RayState state, vec3 p0, vec3 direction, vec3 inverseDirection, float step, float xi,
                      int firstSample, int regularCount, Lighting lighting) {
  ivec2 run = kSkipping ? occupiedSamples(p0, direction, inverseDirection, step, xi, firstSample, regularCount)
                        : ivec2(firstSample, regularCount);
  if (run.x >= run.y) return;
  // Pre-integration: skipped samples break the chain of slabs.
  if (run.x > firstSample) state.haveFront = false;
  vec3 atlasStep = direction * step * atlasUnit();
  vec3 base = (p0 + params.atlasInvSize.w) * atlasUnit();
  int k = run.x;
  do {
    vec3 coord0 = base + (float(k) + xi) * atlasStep;
    vec4 s[kMaxBatch];
    for (int i = 0; i < kBatch; ++i) s[i] = sampleAtlas(coord0 + float(i) * atlasStep);
    float t0 = (float(k) + xi) * step;
    accumulate(state, s[0], coord0, t0, lighting, 1.0, true, false);
    for (int i = 1; i < kBatch; ++i) {
      if (k + i < run.y) accumulate(state, s[i], coord0 + float(i) * atlasStep, t0 + float(i) * step, lighting, 1.0, true, false);
    }
    k = min(k + kBatch, run.y);
  } while (k < run.y && !state.done);
}

// Bisection between the last sample on one side and the first on the other.
float refineIsoHit(vec3 p0, vec3 direction, float tLow, float tHigh, bool aboveAtLow) {
  for (int i = 0; i < kBisectionSteps; ++i) {
    float tMid = 0.5 * (tLow + tHigh);
    bool above = aboveIso(p0 + tMid * direction);
    tLow = above == aboveAtLow ? tMid : tLow;
    tHigh = above == aboveAtLow ? tHigh : tMid;
  }
  return 0.5 * (tLow + tHigh);
}

vec4 shadeIsoHit(vec3 p, Lighting lighting) {
  vec4 c = lookupTransfer(params, transferLut, params.sampling.w);
  if (!kShading) return vec4(c.rgb, 1.0);
  vec4 s;
  vec3 coord;
  uvec4 entry;
  fetchAt(p, s, coord, entry);
  vec3 g = sampleGradient(s, coord);
  vec2 terms = blinnPhongTerms(gradientToWorld(params, g), length(g) > kZeroGradient, lighting.view, lighting.light,
                               lighting.halfway, params.shading, kShininessPower);
  return vec4(shadeColor(c.rgb, terms), 1.0);
}

vec4 overBackground(vec4 premultiplied) {
  vec4 background = vec4(params.background.rgb * params.background.a, params.background.a);
  return premultiplied + (1.0 - premultiplied.a) * background;
}

void main() {
  ivec2 pixel = pixelOfInvocation();
  if (any(greaterThanEqual(pixel, params.imageSize.xy))) return;

  CameraRay ray = cameraRay(params, pixel, kPerspective);
  vec3 inverseDirection = safeInverse(ray.direction);
  vec2 span = intersectBox(ray.origin, ray.direction, inverseDirection, vec3(params.volumeDims.xyz));
  float tEnter = max(span.x, 0.0);
  float rayLength = span.y - tEnter;
  float step = params.sampling.x;

  RayState state;
  state.color = vec4(0.0);
  // Below any windowed value for MIP, above for MinIP, an empty sum otherwise.
  state.value = kMode == kModeMip ? -1.0 : (kMode == kModeMinip ? 2.0 : 0.0);
  state.depth = uintBitsToFloat(0x7f800000u);  // +inf: the ray left or missed the volume
  state.samples = 0.0;
  state.done = false;
  state.above = false;
  state.haveSide = false;
  state.tSide = 0.0;
  state.tHit = 0.0;
  state.front = 0.0;
  state.frontTerms = vec2(1.0, 0.0);
  state.haveFront = false;

  if (rayLength > 0.0) {
    vec3 p0 = ray.origin + tEnter * ray.direction;
    float xi = kJitter ? jitterOffset(uvec2(pixel), params.seed.x) : 0.5;
    int segmentCount = max(int(ceil(rayLength / step)), 1);
    // The last segment is shorter than a step.
    float lastLength = clamp(rayLength - float(segmentCount - 1) * step, 0.0, step);
    float tLast = float(segmentCount - 1) * step + xi * lastLength;
    Lighting lighting = rayLighting(ray.viewWorld);
    vec4 s;
    vec3 coord;
    uvec4 entry;

    int firstRegular = 0;
    if (kPreintegrated && kMode == kModeComposite) {
      // Pre-integration composites slabs between samples; the piece before the first
      // sample is a constant slab of that sample's value.
      float tFirst = segmentCount > 1 ? xi * step : tLast;
      if (fetchAt(p0 + tFirst * ray.direction, s, coord, entry) || !kSkipping) {
        accumulate(state, s, coord, tFirst, lighting, tFirst / step, false, true);
        state.samples += 1.0;
      }
      firstRegular = 1;
    }
    if (kWholeVolumeAtlas) {
      marchWholeVolume(state, p0, ray.direction, inverseDirection, step, xi, firstRegular, segmentCount - 1, lighting);
    } else {
      marchRegularSamples(state, p0, ray.direction, inverseDirection, step, xi, firstRegular, segmentCount - 1, lighting);
    }

    if (!state.done) {
      bool resident = fetchAt(p0 + tLast * ray.direction, s, coord, entry);
      if (resident || !kSkipping) {
        if (!kPreintegrated || segmentCount > 1) {
          // Pre-integrated, the slab from the previous sample is longer than the last segment.
          float ratio = kPreintegrated ? 1.0 - xi + xi * lastLength / step : lastLength / step;
          accumulate(state, s, coord, tLast, lighting, ratio, false, false);
        }
        if (kPreintegrated && kMode == kModeComposite) {
          accumulate(state, s, coord, tLast, lighting, (1.0 - xi) * lastLength / step, false, true);
        }
      } else if (kMode == kModeIsosurface) {
        crossSkippedBrick(state, entry, tLast, tLast);
      }
    }

    if (kMode == kModeComposite) {
      if (!kEarlyTermination || !state.done) state.depth = uintBitsToFloat(0x7f800000u);
    } else if (kMode == kModeMip || kMode == kModeMinip) {
      bool sampled = kMode == kModeMip ? state.value >= 0.0 : state.value <= 1.0;
      vec4 c = lookupTransfer(params, transferLut, clamp(state.value, 0.0, 1.0));
      state.color = sampled ? vec4(c.rgb * c.a, c.a) : vec4(0.0);
    } else if (kMode == kModeAverage || kMode == kModeAdditive) {
      // average: mean windowed value over the ray; additive: integral per voxel length.
      float integral = kMode == kModeAverage ? state.value * step / rayLength : state.value * step / params.sampling.y;
      vec4 c = lookupTransfer(params, transferLut, clamp(integral, 0.0, 1.0));
      state.color = vec4(c.rgb * c.a, c.a);
      state.depth = span.y;
    } else if (kMode == kModeIsosurface && state.done) {
      float tHit = refineIsoHit(p0, ray.direction, state.tSide, state.tHit, state.above);
      state.color = shadeIsoHit(p0 + tHit * ray.direction, lighting);
      state.depth = tHit;
    }
    if (kMode != kModeAverage && kMode != kModeAdditive && !isinf(state.depth)) state.depth += tEnter;
  }
  state.depth += params.origin.w;  // from the eye, not from the shifted origin

  imageStore(colorImage, pixel, overBackground(state.color));
  imageStore(rayInfoImage, pixel, vec4(state.depth, state.samples, 0.0, 0.0));
}
