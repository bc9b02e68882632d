#version 460
#extension GL_GOOGLE_include_directive : require
// A stack of splats over the finished raycast (compositing "over", lib/splat_stack.glsl):
// what its members leave blended over each other, where they lie in front of the raycast's
// termination depth.

#include "shared/geometry_params.h"
#include "lib/splat_fragment.glsl"
#include "lib/splat_stack.glsl"

layout(binding = kGeometryBindingRayInfo, rgba32f) uniform readonly image2D rayInfo;

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;
layout(location = 2) flat in float stackCount;

layout(location = 0) out vec4 frameColor;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  if (splatDepth > imageLoad(rayInfo, ivec2(gl_FragCoord.xy)).x) discard;
  frameColor = stackFragment(color, stackCount).over;
}
