#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// A transition's neighbourhood trajectories as line segments: each invocation evaluates one
// segment's two ends on its voxel's curve with the splats' own trajectoryPoint, the same
// curve in the same float arithmetic as the splat that travels it.

layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;

#include "shared/trajectory_lines.h"
#include "lib/trajectory.glsl"

layout(constant_id = kTrajectorySpecDegree) const int kDegree = 1;

struct LineVertex {
  vec3 position;
  vec3 tangent;
  vec4 color;
};

layout(push_constant, scalar) uniform Constants { TrajectoryLinesConstants constants; };
layout(binding = kTrajectoryBindingSources, scalar) readonly buffer Sources { TrajectorySource sources[]; };
layout(binding = kTrajectoryBindingVertices, scalar) writeonly buffer Vertices { LineVertex vertices[]; };

vec3 pointAt(TrajectorySource source, uint s) {
  vec3 origin = vec3(source.origin[0], source.origin[1], source.origin[2]);
  vec3 destination = vec3(source.destination[0], source.destination[1], source.destination[2]);
  return trajectoryPoint(origin, destination, constants.lift, constants.centre, constants.outward, kDegree,
                         constants.reverse != 0u, float(s) / float(constants.segments));
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= constants.lines * constants.segments) return;
  TrajectorySource source = sources[i / constants.segments];
  uint s = i % constants.segments;
  vec3 a = pointAt(source, s);
  vec3 b = pointAt(source, s + 1u);
  // A segment of no length draws nothing; its tangent is never lit.
  vec3 tangent = a == b ? vec3(0.0) : normalize(b - a);
  uint v = constants.firstVertex + 2u * i;
  vertices[v] = LineVertex(a, tangent, source.color);
  vertices[v + 1u] = LineVertex(b, tangent, source.color);
}
