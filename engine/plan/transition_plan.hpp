// A scene's transition as the renderer draws it (docs/transitions.md), decided on the host:
// once per classification, the animated voxels' splat list in departure order with each
// voxel's destination and departure position, and the raycaster's split rule; then per
// frame t = k / 2^24 the range of the list to draw, each position's t_a and what the
// raycaster keeps in the grid. Both renderers read the same integer decisions (D10), so a
// voxel is drawn by exactly one of them. Pure functions of their inputs (no device).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "anim/levels.hpp"
#include "anim/transition.hpp"
#include "plan/classification_tables.hpp"
#include "plan/splat_set.hpp"
#include "plan/splat_stacks.hpp"
#include "scene/scene.hpp"
#include "shared/geometry_params.h"
#include "shared/raycast_params.h"
#include "shared/trajectory_lines.h"
#include "volume/volume.hpp"
#include "volume/voxel_mask.hpp"

namespace voltra {

// The raycaster's split (shaders/lib/transition_keep.glsl): a sample stays where its value
// lies in [kept.x, kept.y) or it lies outside the selection: its windowed intensity outside
// [selected.x, selected.y], or the sphere's and box's mask below 1/2 at its point.
struct RaycastKeep {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  int rule = shader::kKeepAll;
  glm::dvec2 kept{-kInf, kInf};  // windowed intensity, gradient magnitude per voxel unit, or coordinate
  glm::dvec2 selected{-kInf, kInf};
  int axis = 0;             // kKeepByCoordinate: the index-space axis
  bool positional = false;  // the selection has a sphere or box (its mask decides)
  // `w`: windowed intensity; `m`: gradient magnitude in windowed units per voxel unit; `p`:
  // the index-space point; `inSelection`: the selection's mask at p.
  bool keeps(double w, double m, glm::dvec3 p = glm::dvec3(0.0), double inSelection = 1.0) const {
    if (rule == shader::kKeepAll) return true;
    const double v = rule == shader::kKeepByGradient ? m : (rule == shader::kKeepByCoordinate ? p[axis] : w);
    return (v >= kept.x && v < kept.y) || !(w >= selected.x && w <= selected.y && inSelection >= 0.5);
  }
};

// Which rule a transition's raycast uses: coordinates crop (and by intensity only to keep
// nothing) or, with a selection, which the crop would cut through, compare coordinates;
// intensity and gradient compare. kKeepAll without an animation.
int raycastKeepRule(const Scene& scene);

// When an animated voxel is drawn by the raycaster: before it departs (a transition from
// the volume), after it arrives (to the volume), or never (weight states, neither of which
// is the volume's alone).
enum class GridShare { kUntilDeparture, kAfterArrival, kNever };

// The neighbourhood's trajectories (the scene key `trajectories`): per line, the ends of its
// voxel's curve (as its TransitionRecord's) and the transfer function's colour at its value.
// The device samples them (render/trajectory_lines.hpp), with the model's degree and shape.
struct TrajectoryCurves {
  std::vector<shader::TrajectorySource> sources;
  int segments = 32;
};

struct TransitionModel {
  bool active = false;  // some voxel is animated
  GridShare gridShare = GridShare::kUntilDeparture;
  bool reverseCurve = false;  // the shader runs each control polygon backwards
  anim::LevelTable levels;
  anim::TransitionSettings settings;
  std::vector<uint64_t> offsets;                  // per departure position, its first record; Q + 1 entries
  SplatSet splats;                                // the splat list, in departure order
  std::vector<shader::TransitionRecord> records;  // the same order
  int degree = 1;
  glm::dvec3 liftWorld{0.0};
  glm::dvec3 volumeCentre{0.0};
  double outward = 1.0;
  double gradientPerVoxelUnit = 1.0;  // anim's world gradient -> the raycaster's per voxel unit
  glm::dvec2 selectedWindowed{-RaycastKeep::kInf, RaycastKeep::kInf};
  int keepRule = shader::kKeepAll;
  TrajectoryCurves trajectories;
  std::size_t neighbourhood = 0;  // animated voxels the selection holds (lines are capped)
  VoxelMask highlight;            // the neighbourhood's voxels, with trajectories.highlight
  bool positional = false;        // animation.select has a sphere or box
  VoxelMask selection;            // the voxels they hold (any value; empty if none)
  SplatStacks stacks;             // of the splats at rest in the histogram, where they apply (else empty)
};

// Fails where the scene's animation cannot be drawn (see validateAnimation). A scene whose
// classification and selection animate no voxel gives an inactive model: the volume stays.
TransitionModel buildTransition(const Scene& scene, const Volume& volume, const ClassificationTables& tables);

struct TransitionFrame {
  anim::TransitionState state;
  std::vector<float> positionParameters;  // t_a per departure position (0: at its start, 1: arrived)
  StackFrame stacks;                      // with the model's stacks: those of the drawn range at rest
  CropBox crop;                           // the raycaster's box
  RaycastKeep keep;
};

TransitionFrame transitionFrame(const TransitionModel& model, glm::ivec3 volumeDims, uint32_t k);

// What the renderer cannot draw in a transition, named: the raycaster's split needs composite
// post-classification and splats that are not sorted on the host; weight states move on
// straight lines (D8) over a polygon that has an area.
void validateAnimation(const Scene& scene);

}  // namespace voltra
