// Bricked volume addressing: the page table maps each brick to a slot of the atlas, where
// the brick's voxels sit with an apron copied from its neighbours, so that trilinear
// filtering (and on-the-fly gradients, apron 2) inside a brick never reads another slot.
// An index-space point p inside brick b is read at atlas texel p + atlasOffset(b).
// C++ twins: engine/volume/bricking.hpp (BrickLayout, slotFirstVoxel: the layout it
// addresses), engine/volume/empty_space.hpp (unpackOccupancyParts: the page entry's parts)
// and engine/reference/sampling.hpp (the trilinear reconstruction corners reproduce).
#ifndef VOLTRA_LIB_BRICK_SAMPLING_GLSL
#define VOLTRA_LIB_BRICK_SAMPLING_GLSL

#include "shared/raycast_params.h"
#include "lib/ray.glsl"

// The brick containing p; points on the far faces belong to the last brick.
ivec3 brickOfPoint(RaycastParams params, vec3 p) {
  return clamp(ivec3(floor(p / float(params.brickSize))), ivec3(0), params.brickGrid - 1);
}

// Ray parameter (same origin as p0) at which the ray leaves `brick`.
float brickExit(RaycastParams params, vec3 p0, vec3 inverseDirection, ivec3 brick) {
  vec3 farFace = vec3(brick + ivec3(greaterThanEqual(inverseDirection, vec3(0.0)))) * float(params.brickSize);
  vec3 tFar = (farFace - p0) * inverseDirection;
  return min(min(tFar.x, tFar.y), tFar.z);
}

// Atlas texel coordinate minus index coordinate for a resident brick. A whole-volume slot
// (the only one: at the atlas origin) holds brick b at its own index coordinates.
vec3 atlasOffset(RaycastParams params, uvec4 entry, ivec3 brick, bool wholeVolume) {
  if (wholeVolume) return vec3(params.apron);
  uvec3 slotCoord = uvec3(entry.x, entry.x >> 10u, entry.x >> 20u) & 1023u;
  return vec3(slotCoord * uvec3(params.atlasSlotExtent)) + params.apron - vec3(brick * params.brickSize);
}

// Ray parameters (from p0, like brickExit) of a resident brick's occupied run: from the
// first entry into either of its two occupancy parts to the last exit (x > y: the ray
// misses both). `twoParts` false: the entry holds one box (shared/raycast_params.h).
vec2 occupancySpan(uvec4 entry, ivec3 brick, int brickSize, bool twoParts, vec3 p0, vec3 direction,
                   vec3 inverseDirection) {
  vec3 origin = vec3(brick * brickSize);
  if (!twoParts) {
    vec3 lo = origin + 0.5 * vec3(uvec3(entry.y, entry.y >> 10u, entry.y >> 20u) & 1023u);
    vec3 hi = origin + 0.5 * vec3(uvec3(entry.z, entry.z >> 10u, entry.z >> 20u) & 1023u);
    return intersectBox(p0 - lo, direction, inverseDirection, hi - lo);
  }
  const uvec4 shifts = uvec4(0u, 8u, 16u, 24u);
  vec4 b0 = vec4((uvec4(entry.y) >> shifts) & 255u);
  vec4 b1 = vec4((uvec4(entry.z) >> shifts) & 255u);
  vec4 b2 = vec4((uvec4(entry.w) >> shifts) & 255u);
  vec3 loA = origin + 0.5 * b0.xyz;
  vec3 hiA = origin + 0.5 * vec3(b0.w, b1.xy);
  vec3 loB = origin + 0.5 * vec3(b1.zw, b2.x);
  vec3 hiB = origin + 0.5 * b2.yzw;
  vec2 a = intersectBox(p0 - loA, direction, inverseDirection, hiA - loA);
  vec2 b = intersectBox(p0 - loB, direction, inverseDirection, hiB - loB);
  bool hitA = a.x <= a.y;
  bool hitB = b.x <= b.y;
  return hitA && hitB ? vec2(min(a.x, b.x), max(a.y, b.y)) : (hitA ? a : b);
}

// Trilinear reconstruction from a corner atlas (AtlasEncoding::kCorners8 and kCorners16):
// each texel holds the eight voxels of the cell whose lowest corner it is, corner i the
// voxel at offset (i & 1, i >> 1 & 1, i >> 2), so one load serves a sample where the
// sampler reads eight texels (docs/rendering.md, "Corner atlas"); the reconstruction is
// seed 004 eq. 4.3, the reference's VolumeSampler::value.

// The texel to load for a sample at unnormalized atlas coordinate `texel` (voxel centres
// at half-integers), and the sample's position `f` in that cell.
ivec3 cornerCell(vec3 texel, out vec3 f) {
  vec3 cell = floor(texel - 0.5);
  f = texel - 0.5 - cell;
  return ivec3(cell);
}

// The sample from the loaded texel: `bits` 8 (RGBA16UI, two corners per channel) or 16
// (RGBA32UI). The value is the voxel atlas's unorm one (v / 255, v / 65535).
float cornersTrilinear(uvec4 words, vec3 f, int bits) {
  vec4 near, far;  // z0 and z1: (x0, y0), (x1, y0), (x0, y1), (x1, y1)
  float scale;
  if (bits == 8) {
    near = vec4(uvec4(words.xy, words.xy >> 8u).xzyw & 255u);
    far = vec4(uvec4(words.zw, words.zw >> 8u).xzyw & 255u);
    scale = 1.0 / 255.0;
  } else {
    near = vec4(uvec4(words.xy, words.xy >> 16u).xzyw & 65535u);
    far = vec4(uvec4(words.zw, words.zw >> 16u).xzyw & 65535u);
    scale = 1.0 / 65535.0;
  }
  vec4 alongZ = mix(near, far, f.z);
  vec2 alongY = mix(alongZ.xy, alongZ.zw, f.y);
  return mix(alongY.x, alongY.y, f.x) * scale;
}

#endif
