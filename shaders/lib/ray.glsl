// Camera rays and their intersection with the volume's box, in index space.
// A ray is p(t) = origin + t * direction, t in world units along a unit world-space
// direction, p in voxel index coordinates (voxel i covers [i, i+1), centre i + 0.5).
// The origin is the point `shift` world units from the eye along the ray (see
// RaycastParams); t is measured from there. C++ twin: engine/reference/ray.hpp (cameraRay,
// intersectBox).
#ifndef VOLTRA_LIB_RAY_GLSL
#define VOLTRA_LIB_RAY_GLSL

#include "shared/raycast_params.h"

struct CameraRay {
  vec3 origin;     // index space
  vec3 direction;  // index units per world unit
  vec3 viewWorld;  // unit vector from the sample towards the eye, world space
};

// Pixel centre -> image-plane coordinates in [-half, half], row 0 at the top. The offset
// from the image centre in pixels is exact in float; with an exact pixel pitch (one
// pixel per voxel, say) so is the point, and rays meant to run in a face do.
vec2 imagePlanePoint(RaycastParams params, ivec2 pixel) {
  vec2 offset = vec2(float(pixel.x) + 0.5 - params.imageCentre.x, params.imageCentre.y - float(pixel.y) - 0.5);
  return offset * params.pixelPitch;
}

CameraRay cameraRay(RaycastParams params, ivec2 pixel, bool perspective) {
  vec2 q = imagePlanePoint(params, pixel);
  CameraRay ray;
  if (perspective) {
    // World direction forward + q.x right + q.y up has length n = sqrt(1 + |q|^2).
    float q2 = dot(q, q);
    float inverseLength = inversesqrt(1.0 + q2);
    // eye + shift d = (eye + shift forward) + shift (d - forward), and
    // d - forward = (q.x right + q.y up) / n - forward |q|^2 / (n (1 + n)): no cancellation.
    float axial = q2 * inverseLength / (1.0 + 1.0 / inverseLength);
    ray.origin = params.rayOrigin + (q.x * params.shiftedRight + q.y * params.shiftedUp) * inverseLength -
                 axial * params.shiftedForward;
    ray.direction = (params.forward + q.x * params.right + q.y * params.up) * inverseLength;
    ray.viewWorld = -(params.forwardWorld + q.x * params.rightWorld + q.y * params.upWorld) * inverseLength;
  } else {
    ray.origin = params.rayOrigin + q.x * params.right + q.y * params.up;
    ray.direction = params.forward;
    ray.viewWorld = -params.forwardWorld;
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
// A ray parallel to a slab (direction exactly 0 there) is inside it for all t when its
// origin lies in the closed slab, including on either face, and never otherwise.
vec2 intersectBox(vec3 origin, vec3 direction, vec3 inverseDirection, vec3 boxMax) {
  const float kFar = 3.0e38;
  vec3 t0 = (vec3(0.0) - origin) * inverseDirection;
  vec3 t1 = (boxMax - origin) * inverseDirection;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  bvec3 parallel = equal(direction, vec3(0.0));
  bvec3 inside = bvec3(uvec3(greaterThanEqual(origin, vec3(0.0))) & uvec3(lessThanEqual(origin, boxMax)));
  vec3 parallelNear = mix(vec3(kFar), vec3(-kFar), inside);
  tNear = mix(tNear, parallelNear, parallel);
  tFar = mix(tFar, -parallelNear, parallel);
  return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}

#endif
