// A transition's neighbourhood trajectories generated on the device (shaders/
// trajectory_lines.comp, engine/render/trajectory_lines.cpp): one source per line, the
// push constants and the bindings. The output is the line pass's vertex layout
// (render::LineVertex: position, unit tangent, straight RGBA; 40 bytes, scalar).
#ifndef VOLTRA_SHARED_TRAJECTORY_LINES_H
#define VOLTRA_SHARED_TRAJECTORY_LINES_H

#include "shared/bridge.h"

VOLTRA_SHARED_BEGIN

VOLTRA_CONST(uint, kTrajectoryBindingSources, 0)   // TrajectorySource[]
VOLTRA_CONST(uint, kTrajectoryBindingVertices, 1)  // the line pass's vertices, written from firstVertex

VOLTRA_CONST(uint, kTrajectorySpecDegree, 3)  // the Bezier degree (1..3)

// One voxel's curve: the ends of its TransitionRecord and its transfer-function colour. 40 bytes.
struct TrajectorySource {
  float origin[3];
  float destination[3];
  vec4 color;
};

struct TrajectoryLinesConstants {
  vec3 lift;  // l n_h in world units, as GeometryParams.liftWorld
  float outward;
  vec3 centre;  // the volume's centre in the world
  uint reverse;
  uint lines;
  uint segments;
  uint firstVertex;
  uint pad;
};

VOLTRA_SHARED_END

#endif
