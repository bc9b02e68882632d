#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Lines into the geometry layer: premultiplied colour (blended over) and depth moments (added).

#include "shared/geometry_params.h"
#include "lib/geometry_layer.glsl"
#include "lib/line_fragment.glsl"

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };

layout(location = 0) in vec4 lineColor;
layout(location = 1) flat in vec3 lineTangent;
layout(location = 2) in vec3 worldPosition;
layout(location = 3) in float lineDepth;

layout(location = 0) out vec4 layerColor;
layout(location = 1) out vec2 layerMoments;

void main() {
  vec4 color = lineFragment(params, lineColor, lineTangent, worldPosition);
  layerColor = color;
  layerMoments = depthMoments(color, lineDepth);
}
