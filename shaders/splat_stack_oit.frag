#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// A stack of splats into the weighted blended OIT layer (lib/splat_stack.glsl): its members'
// weighted colours and depth moments summed, the revealage times their transmittance.

#include "shared/geometry_params.h"
#include "lib/geometry_layer.glsl"
#include "lib/splat_fragment.glsl"
#include "lib/splat_stack.glsl"

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;
layout(location = 2) flat in float stackCount;

layout(location = 0) out vec4 accumulation;
layout(location = 1) out vec2 layerMoments;
layout(location = 2) out float revealage;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  StackFragment stack = stackFragment(color, stackCount);
  accumulation = stackCount * color * oitWeight(splatDepth, params.depthScale, color.a);
  layerMoments = vec2(stack.alphaSum * splatDepth, stack.alphaSum);
  revealage = stack.over.a;
}
