// The isosurface's hit: the crossing between the last sample on one side of the iso value
// and the first on the other, refined by bisection, shaded opaque with the transfer
// function's colour at the iso value. C++ twin: engine/reference/isosurface.cpp
// (refineIsoHit, shadeIsoHit).
#ifndef VOLTRA_LIB_ISOSURFACE_GLSL
#define VOLTRA_LIB_ISOSURFACE_GLSL

#include "shared/raycast_params.h"
#include "lib/classification.glsl"
#include "lib/gradient.glsl"
#include "lib/point_sample.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/shading.glsl"

const int kBisectionSteps = 12;

// Is the windowed value at p at or above the iso value? Skipped bricks lie entirely on
// one side, recorded in their page entry.
bool aboveIso(RaycastParams params, vec3 p) {
  PointSample s = sampleAtPoint(params, p);
  if (!s.resident) return (s.entry.w & kPageAboveIso) != 0u;
  return windowValue(params, s.value.r) >= params.isoValue;
}

// Bisection between the last sample on one side (tLow, `aboveAtLow`) and the first on the other.
float refineIsoHit(RaycastParams params, vec3 p0, vec3 direction, float tLow, float tHigh, bool aboveAtLow) {
  for (int i = 0; i < kBisectionSteps; ++i) {
    float tMid = 0.5 * (tLow + tHigh);
    bool above = aboveIso(params, p0 + tMid * direction);
    tLow = above == aboveAtLow ? tMid : tLow;
    tHigh = above == aboveAtLow ? tHigh : tMid;
  }
  return 0.5 * (tLow + tHigh);
}

vec4 shadeIsoHit(RaycastParams params, vec3 p, Lighting lighting) {
  vec4 c = transferTable(params.isoValue);
  if (!kShading) return vec4(c.rgb, 1.0);
  PointSample s = sampleAtPoint(params, p);
  vec3 g = atlasGradient(s.value, s.coord);
  vec2 terms = shadingTerms(params, gradientToWorld(params, g), length(g) > kZeroGradient, lighting, kShininessPower);
  return vec4(shadeColor(c.rgb, terms), 1.0);
}

#endif
