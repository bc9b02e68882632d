// Bricked volume addressing: the page table maps each brick to a slot of the atlas, where
// the brick's voxels sit with an apron copied from its neighbours, so that trilinear
// filtering (and on-the-fly gradients, apron 2) inside a brick never reads another slot.
// An index-space point p inside brick b is read at atlas texel p + atlasOffset(b).
// C++ twin: engine/reference/bricks.hpp (and engine/volume/bricking.hpp builds the layout).
#ifndef VOLTRA_LIB_BRICK_SAMPLING_GLSL
#define VOLTRA_LIB_BRICK_SAMPLING_GLSL

#include "shared/raycast_params.h"

// The brick containing p; points on the far faces belong to the last brick.
ivec3 brickOfPoint(RaycastParams params, vec3 p) {
  return clamp(ivec3(floor(p / float(params.brickGrid.w))), ivec3(0), params.brickGrid.xyz - 1);
}

// Ray parameter (same origin as p0) at which the ray leaves `brick`.
float brickExit(RaycastParams params, vec3 p0, vec3 inverseDirection, ivec3 brick) {
  vec3 farFace = vec3(brick + ivec3(greaterThanEqual(inverseDirection, vec3(0.0)))) * float(params.brickGrid.w);
  vec3 tFar = (farFace - p0) * inverseDirection;
  return min(min(tFar.x, tFar.y), tFar.z);
}

// Atlas texel coordinate minus index coordinate for a resident brick.
vec3 atlasOffset(RaycastParams params, uvec4 entry, ivec3 brick) {
  uvec3 slotCoord = uvec3(entry.x, entry.x >> 10u, entry.x >> 20u) & 1023u;
  return vec3(slotCoord) * float(params.atlasSlots.w) + params.atlasInvSize.w - vec3(brick * params.brickGrid.w);
}

// Occupancy box of a resident brick in index space: the region where samples can have
// non-zero opacity, stored in half-voxel units relative to the brick origin.
void occupancyBox(RaycastParams params, uvec4 entry, ivec3 brick, out vec3 lo, out vec3 hi) {
  vec3 origin = vec3(brick * params.brickGrid.w);
  lo = origin + 0.5 * vec3(uvec3(entry.y, entry.y >> 10u, entry.y >> 20u) & 1023u);
  hi = origin + 0.5 * vec3(uvec3(entry.z, entry.z >> 10u, entry.z >> 20u) & 1023u);
}

#endif
