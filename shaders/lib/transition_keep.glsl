// A transition's split in the raycaster (transitions §2.6): a sample stays in the grid where
// its value lies in the kept levels' range, or it lies outside the selection (its intensity
// outside the selection's window, or the sphere's and box's mask below 1/2 at its point);
// elsewhere its voxels have left and the splats draw them, so it is transparent. The value
// is the windowed intensity, the gradient magnitude, or the sample's coordinate along a
// coordinate delay's axis (with a selection: the crop would take unselected voxels too).
// Value bounds lie midway between attained values of neighbouring levels (the host's
// keptValueBounds), so float rounding of an attained value cannot cross them; coordinate
// bounds are the kept voxel planes' faces.
// C++ twin: engine/plan/transition_plan.hpp (RaycastKeep::keeps).
#ifndef VOLTRA_LIB_TRANSITION_KEEP_GLSL
#define VOLTRA_LIB_TRANSITION_KEEP_GLSL

#include "shared/raycast_params.h"

// `w`: windowed intensity; `m`: gradient magnitude in windowed units per voxel unit; `p`:
// the index-space point; `inSelection`: the selection's mask at p (1 without a sphere or box).
bool keptInGrid(RaycastParams params, float w, float m, vec3 p, float inSelection, int keep) {
  float v = keep == kKeepByGradient ? m : (keep == kKeepByCoordinate ? p[params.keepAxis] : w);
  bool kept = v >= params.keptValues.x && v < params.keptValues.y;
  bool selected = w >= params.selectedValues.x && w <= params.selectedValues.y && inSelection >= 0.5;
  return kept || !selected;
}

#endif
