#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Splats into the geometry layer by weighted blended order-independent transparency:
// weighted colour (added), depth moments (added), revealage (multiplied by 1 - alpha).

#include "shared/geometry_params.h"
#include "lib/geometry_layer.glsl"
#include "lib/splat_fragment.glsl"

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;

layout(location = 0) out vec4 accumulation;
layout(location = 1) out vec2 layerMoments;
layout(location = 2) out float revealage;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  accumulation = color * oitWeight(splatDepth, params.depthScale, color.a);
  layerMoments = depthMoments(color, splatDepth);
  revealage = color.a;
}
