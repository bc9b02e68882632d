#version 460
#extension GL_GOOGLE_include_directive : require
// Splats into the geometry layer: premultiplied colour (blended over) and depth moments
// (added), for the raycaster to insert at the layer's depth.

#include "lib/geometry_layer.glsl"
#include "lib/splat_fragment.glsl"

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;

layout(location = 0) out vec4 layerColor;
layout(location = 1) out vec2 layerMoments;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  layerColor = color;
  layerMoments = depthMoments(color, splatDepth);
}
