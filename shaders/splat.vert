#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Point-sprite splats: one point per splatted voxel (shared/geometry_params.h SplatRecord),
// read as vertex attributes (under a budget, kSubset, the subset's, each standing for several).
// The fragment stages (splat_*.frag) apply the footprint.

#include "shared/geometry_params.h"
#include "lib/splat_vertex.glsl"
#include "lib/splat_subset.glsl"

layout(constant_id = kGeometrySpecShading) const bool kShading = false;
layout(constant_id = kGeometrySpecHeadlight) const bool kHeadlight = true;
layout(constant_id = kGeometrySpecPerspective) const bool kPerspective = true;
layout(constant_id = kGeometrySpecShininessPower) const int kShininessPower = 0;
layout(constant_id = kSplatSpecSubset) const bool kSubset = false;

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };
layout(binding = kGeometryBindingTransfer) uniform sampler1D transferTable;

layout(location = 0) in uint voxel;
layout(location = 1) in float windowed;
layout(location = 2) in vec3 gradient;

layout(location = 0) flat out vec4 splatColor;
layout(location = 1) flat out float splatDepth;

void main() {
  vec4 classified = textureLod(transferTable, windowed * params.transferCoordinates.x + params.transferCoordinates.y, 0.0);
  if (kSubset) classified.a = subsetOpacity(classified.a, params.subsetExponent);
  SplatVertex v = splatVertex(params, voxelCentre(params, voxel), gradient, classified, kPerspective, kShading, kHeadlight, kShininessPower);
  gl_Position = v.clip;
  gl_PointSize = v.pointSize;
  splatColor = v.color;
  splatDepth = v.depth;
}
