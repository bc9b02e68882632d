// A transitioning voxel's path (transitions D5, D6): its control polygon from the grid
// position g to the destination h, degree 1: g h; 2: g, h + l n_h, h; 3: g, g + kappa (g - c),
// h + l n_h, h; reversed for a reverse transition; evaluated by De Casteljau, whose convex
// combinations return the end points exactly at u = 0 and 1.
// C++ twins: engine/anim/trajectory.cpp (controlPolygon), engine/anim/bezier.hpp (deCasteljau).
#ifndef VOLTRA_LIB_TRAJECTORY_GLSL
#define VOLTRA_LIB_TRAJECTORY_GLSL

vec3 blend(vec3 a, vec3 b, float u) { return (1.0 - u) * a + u * b; }

// The control points as named values, not an array: indexed in loops, a local array made
// lavapipe's vertex stage take nearly four times the instructions (docs/rendering.md).
vec3 trajectoryPoint(vec3 grid, vec3 destination, vec3 lift, vec3 centre, float outward, int degree, bool reverse,
                     float u) {
  vec3 start = reverse ? destination : grid;
  vec3 end = reverse ? grid : destination;
  if (degree == 1) return blend(start, end, u);
  vec3 lifted = destination + lift;
  if (degree == 2) return blend(blend(start, lifted, u), blend(lifted, end, u), u);
  vec3 away = grid + outward * (grid - centre);
  vec3 b1 = reverse ? lifted : away;
  vec3 b2 = reverse ? away : lifted;
  vec3 c0 = blend(start, b1, u), c1 = blend(b1, b2, u), c2 = blend(b2, end, u);
  return blend(blend(c0, c1, u), blend(c1, c2, u), u);
}

#endif
