#version 460
#extension GL_GOOGLE_include_directive : require
// A stack of splats into the geometry layer (lib/splat_stack.glsl): what its members leave
// blended over each other, and the sums of their depth moments.

#include "lib/geometry_layer.glsl"
#include "lib/splat_fragment.glsl"
#include "lib/splat_stack.glsl"

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;
layout(location = 2) flat in float stackCount;

layout(location = 0) out vec4 layerColor;
layout(location = 1) out vec2 layerMoments;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  StackFragment stack = stackFragment(color, stackCount);
  layerColor = stack.over;
  layerMoments = vec2(stack.alphaSum * splatDepth, stack.alphaSum);
}
