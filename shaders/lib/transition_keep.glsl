// A transition's split in the raycaster by value (transitions §2.6): a sample stays in the
// grid where its value lies in the kept levels' range, or its intensity outside the
// selection; elsewhere its voxels have left and the splats draw them, so it is transparent.
// The bounds lie midway between attained values of neighbouring levels (the host's
// keptValueBounds), so float rounding of an attained value cannot cross them.
// C++ twin: engine/plan/transition_plan.hpp (RaycastKeep::keeps).
#ifndef VOLTRA_LIB_TRANSITION_KEEP_GLSL
#define VOLTRA_LIB_TRANSITION_KEEP_GLSL

#include "shared/raycast_params.h"

// `w`: windowed intensity; `m`: gradient magnitude in windowed units per voxel unit.
bool keptInGrid(RaycastParams params, float w, float m, int keep) {
  float v = keep == kKeepByGradient ? m : w;
  bool kept = v >= params.keptValues.x && v < params.keptValues.y;
  bool selected = w >= params.selectedValues.x && w <= params.selectedValues.y;
  return kept || !selected;
}

#endif
