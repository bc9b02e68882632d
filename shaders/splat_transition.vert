#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Splats in a transition (docs/transitions.md): each voxel of the drawn range of the splat
// list sits on its trajectory from its origin to its destination at its level's t_a, which
// the host decided once for the frame (0: still at its start, 1: arrived). A voxel of the
// trajectories' neighbourhood takes the highlight's tint (kHighlight). Otherwise as
// splat.vert.

#include "shared/geometry_params.h"
#include "lib/highlight.glsl"
#include "lib/splat_vertex.glsl"
#include "lib/splat_subset.glsl"
#include "lib/trajectory.glsl"

layout(constant_id = kGeometrySpecShading) const bool kShading = false;
layout(constant_id = kGeometrySpecHeadlight) const bool kHeadlight = true;
layout(constant_id = kGeometrySpecPerspective) const bool kPerspective = true;
layout(constant_id = kGeometrySpecShininessPower) const int kShininessPower = 0;
layout(constant_id = kSplatSpecSubset) const bool kSubset = false;
layout(constant_id = kSplatSpecTrajectoryDegree) const int kDegree = 1;
layout(constant_id = kSplatSpecHighlight) const bool kHighlight = false;

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };
layout(binding = kGeometryBindingTransfer) uniform sampler1D transferTable;
layout(binding = kGeometryBindingTransition, std430) readonly buffer Parameters { float positionParameter[]; };
layout(binding = kGeometryBindingHighlight) uniform sampler3D highlightMask;

layout(location = 0) in uint voxel;
layout(location = 1) in float windowed;
layout(location = 2) in vec3 gradient;
layout(location = 3) in vec3 origin;
layout(location = 4) in vec3 destination;
layout(location = 5) in uint position;

layout(location = 0) flat out vec4 splatColor;
layout(location = 1) flat out float splatDepth;

void main() {
  vec4 classified = textureLod(transferTable, windowed * params.transferCoordinates.x + params.transferCoordinates.y, 0.0);
  if (kSubset) classified.a = subsetOpacity(classified.a, params.subsetExponent);
  if (kHighlight) {
    float h = voxelHighlight(highlightMask, voxelCoordinates(voxel, params.volumeDims), params.highlightOrigin,
                             params.highlightExtent);
    classified.rgb = highlightedColor(classified.rgb, params.highlightColor, params.highlightStrength, h);
  }
  vec3 world = trajectoryPoint(origin, destination, params.liftWorld, params.volumeCentre,
                               params.outward, kDegree, params.reverse != 0u, positionParameter[position]);
  SplatVertex v = splatVertex(params, world, gradient, classified, kPerspective, kShading, kHeadlight, kShininessPower);
  gl_Position = v.clip;
  gl_PointSize = v.pointSize;
  splatColor = v.color;
  splatDepth = v.depth;
}
