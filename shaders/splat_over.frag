#version 460
#extension GL_GOOGLE_include_directive : require
// Splats over the finished raycast (compositing "over"): blended over the frame's colour
// where they lie in front of the raycast's termination depth; right only where the volume
// is opaque (docs/rendering.md, "Splats and lines with the volume").

#include "shared/geometry_params.h"
#include "lib/splat_fragment.glsl"

layout(binding = kGeometryBindingRayInfo, rgba32f) uniform readonly image2D rayInfo;

layout(location = 0) flat in vec4 splatColor;
layout(location = 1) flat in float splatDepth;

layout(location = 0) out vec4 frameColor;

void main() {
  vec4 color;
  if (!splatFragment(splatColor, gl_PointCoord, color)) discard;
  if (splatDepth > imageLoad(rayInfo, ivec2(gl_FragCoord.xy)).x) discard;
  frameColor = color;
}
