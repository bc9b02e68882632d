// Camera rays and their intersection with the volume's box, in index space.
// A ray is p(t) = origin + t * direction, t in world units along a unit world-space
// direction, p in voxel index coordinates (voxel i covers [i, i+1), centre i + 0.5).
// C++ twin: engine/reference/ray.hpp.
#ifndef VOLTRA_LIB_RAY_GLSL
#define VOLTRA_LIB_RAY_GLSL

#include "shared/raycast_params.h"

struct CameraRay {
  vec3 origin;     // index space
  vec3 direction;  // index units per world unit
  vec3 viewWorld;  // unit vector from the sample towards the eye, world space
};

// Pixel centre -> image-plane coordinates in [-half, half], row 0 at the top.
vec2 imagePlanePoint(RaycastParams params, ivec2 pixel) {
  vec2 ndc = vec2(2.0 * (float(pixel.x) + 0.5) * params.projection.z - 1.0,
                  1.0 - 2.0 * (float(pixel.y) + 0.5) * params.projection.w);
  return ndc * params.projection.xy;
}

CameraRay cameraRay(RaycastParams params, ivec2 pixel, bool perspective) {
  vec2 q = imagePlanePoint(params, pixel);
  CameraRay ray;
  if (perspective) {
    // World direction forward + q.x right + q.y up has length sqrt(1 + |q|^2).
    float inverseLength = inversesqrt(1.0 + dot(q, q));
    ray.origin = params.origin.xyz;
    ray.direction = (params.forward.xyz + q.x * params.right.xyz + q.y * params.up.xyz) * inverseLength;
    ray.viewWorld = -(params.forwardWorld.xyz + q.x * params.rightWorld.xyz + q.y * params.upWorld.xyz) * inverseLength;
  } else {
    ray.origin = params.origin.xyz + q.x * params.right.xyz + q.y * params.up.xyz;
    ray.direction = params.forward.xyz;
    ray.viewWorld = -params.forwardWorld.xyz;
  }
  return ray;
}

// 1/d with zero components replaced by a huge finite value of the same sign, so that
// slab distances are finite or infinite but never NaN (0 * inf), for rays parallel to
// an axis or lying in a face plane.
vec3 safeInverse(vec3 d) {
  const float kTiny = 1e-30;
  vec3 magnitude = max(abs(d), vec3(kTiny));
  return mix(vec3(1.0), vec3(-1.0), lessThan(d, vec3(0.0))) / magnitude;
}

// Slab test against [0, boxMax]; returns (tEnter, tExit), empty when tExit <= tEnter.
vec2 intersectBox(vec3 origin, vec3 inverseDirection, vec3 boxMax) {
  vec3 t0 = (vec3(0.0) - origin) * inverseDirection;
  vec3 t1 = (boxMax - origin) * inverseDirection;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}

#endif
