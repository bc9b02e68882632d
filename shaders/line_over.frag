#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Lines over the finished raycast, depth-tested against its termination depth.

#include "shared/geometry_params.h"
#include "lib/line_fragment.glsl"

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };
layout(binding = kGeometryBindingRayInfo, rgba32f) uniform readonly image2D rayInfo;

layout(location = 0) in vec4 lineColor;
layout(location = 1) flat in vec3 lineTangent;
layout(location = 2) in vec3 worldPosition;
layout(location = 3) in float lineDepth;

layout(location = 0) out vec4 frameColor;

void main() {
  if (lineDepth > imageLoad(rayInfo, ivec2(gl_FragCoord.xy)).x) discard;
  frameColor = lineFragment(params, lineColor, lineTangent, worldPosition);
}
