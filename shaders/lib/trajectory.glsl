// A transitioning voxel's path (transitions D5, D6): its control polygon from the grid
// position g to the destination h, degree 1: g h; 2: g, h + l n_h, h; 3: g, g + kappa (g - c),
// h + l n_h, h; reversed for a reverse transition; evaluated by De Casteljau, whose convex
// combinations return the end points exactly at u = 0 and 1.
// C++ twins: engine/anim/trajectory.cpp (controlPolygon), engine/anim/bezier.hpp (deCasteljau).
#ifndef VOLTRA_LIB_TRAJECTORY_GLSL
#define VOLTRA_LIB_TRAJECTORY_GLSL

vec3 blend(vec3 a, vec3 b, float u) { return (1.0 - u) * a + u * b; }

vec3 trajectoryPoint(vec3 grid, vec3 destination, vec3 lift, vec3 centre, float outward, int degree, bool reverse,
                     float u) {
  vec3 b[4];
  if (degree == 1) {
    b[0] = grid;
    b[1] = destination;
  } else if (degree == 2) {
    b[0] = grid;
    b[1] = destination + lift;
    b[2] = destination;
  } else {
    b[0] = grid;
    b[1] = grid + outward * (grid - centre);
    b[2] = destination + lift;
    b[3] = destination;
  }
  if (reverse) {
    for (int i = 0; i < (degree + 1) / 2; ++i) {
      vec3 swapped = b[i];
      b[i] = b[degree - i];
      b[degree - i] = swapped;
    }
  }
  for (int r = 1; r <= degree; ++r) {
    for (int i = 0; i + r <= degree; ++i) b[i] = blend(b[i], b[i + 1], u);
  }
  return b[0];
}

#endif
