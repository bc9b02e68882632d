#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// A stack of a transition's arrived splats (lib/splat_stack.glsl): one point at its members'
// shared destination with their colour (the transfer function at their value, tinted where
// they belong to the neighbourhood) and the number of them that have arrived. Unshaded: the
// members of a stack differ in their gradients.

#include "shared/geometry_params.h"
#include "lib/highlight.glsl"
#include "lib/splat_vertex.glsl"

layout(constant_id = kGeometrySpecPerspective) const bool kPerspective = true;
layout(constant_id = kSplatSpecHighlight) const bool kHighlight = false;

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };
layout(binding = kGeometryBindingTransfer) uniform sampler1D transferTable;
layout(binding = kGeometryBindingHighlight) uniform sampler3D highlightMask;

layout(location = 0) in vec3 destination;
layout(location = 1) in float windowed;
layout(location = 2) in uint voxel;
layout(location = 3) in uint arrived;

layout(location = 0) flat out vec4 splatColor;
layout(location = 1) flat out float splatDepth;
layout(location = 2) flat out float stackCount;

void main() {
  vec4 classified = textureLod(transferTable, windowed * params.transferCoordinates.x + params.transferCoordinates.y, 0.0);
  if (kHighlight) {
    float h = voxelHighlight(highlightMask, voxelCoordinates(voxel, params.volumeDims), params.highlightOrigin,
                             params.highlightExtent);
    classified.rgb = highlightedColor(classified.rgb, params.highlightColor, params.highlightStrength, h);
  }
  SplatVertex v = splatVertex(params, destination, vec3(0.0), classified, kPerspective, false, false, 0);
  gl_Position = v.clip;
  gl_PointSize = v.pointSize;
  splatColor = v.color;
  splatDepth = v.depth;
  stackCount = float(arrived);
}
