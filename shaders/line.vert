#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Lines: two vertices per segment (world position, the segment's unit tangent, straight
// colour), projected as the raycaster projects; line_*.frag light them.

#include "shared/geometry_params.h"
#include "lib/projection.glsl"

layout(constant_id = kGeometrySpecPerspective) const bool kPerspective = true;

layout(binding = kGeometryBindingParams, scalar) uniform Params { GeometryParams params; };

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 tangent;
layout(location = 2) in vec4 color;

layout(location = 0) out vec4 lineColor;  // interpolated: colours by value vary along a segment
layout(location = 1) flat out vec3 lineTangent;
layout(location = 2) out vec3 worldPosition;
layout(location = 3) out float lineDepth;

void main() {
  ProjectedPoint p = projectPoint(position, params.eye, params.forward, params.right, params.up, params.halfExtent,
                                  params.imageSize, kPerspective);
  gl_Position = p.clip;
  lineColor = color;
  lineTangent = tangent;
  worldPosition = position;
  lineDepth = p.depth;
}
