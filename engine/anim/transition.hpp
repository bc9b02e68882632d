// A transition as data (docs/transitions.md): TransitionSettings, resolved once from the
// scene's `animation` key and the staggering attribute's levels, and TransitionState, what
// one frame t = k / 2^24 hands to both renderers: t', the departed and arrived levels
// decided once on the host (D10), the t_a table of the levels in motion (D11, eased), the
// records of the splat list to draw and the levels the raycaster keeps. The splat list
// holds the animated voxels sorted by (departure position, voxel index).
#pragma once

#include <cstdint>
#include <vector>

#include "anim/levels.hpp"
#include "anim/ptf.hpp"
#include "anim/stagger.hpp"
#include "scene/animation_settings.hpp"

namespace voltra::anim {

struct TransitionSettings {
  DelayAttribute attribute = DelayAttribute::kZ;
  DelayOrder order = DelayOrder::kAscending;
  bool reverse = false;  // histogram -> volume
  int levels = 1;        // Q
  double delay = 0.0;    // d, "optimal" resolved (D9)
  bool integerDelay = true;
  Ptf ptf = Ptf::identity();  // in the order of departure
  Easing easing = Easing::kNone;
  // Exact integer decisions (D10) apply: integer delay and the identity PTF.
  bool exact() const { return integerDelay && ptf.isIdentity(); }
  int positionOf(int level) const { return order == DelayOrder::kAscending ? level : levels - 1 - level; }
  int levelAt(int position) const { return positionOf(position); }  // the map is its own inverse
};

// Fails for an empty level table (no animated voxel: nothing to stagger) naming the attribute.
TransitionSettings resolveTransition(const AnimationSettings& settings, const LevelTable& levels);

// Per departure position p: the first record of its voxels in the splat list; Q + 1 entries.
std::vector<uint64_t> splatLevelOffsets(const TransitionSettings& transition, const LevelTable& levels);
// The splat list's voxel order (indices into the animated voxels): by departure position,
// then voxel index (a stable counting sort).
std::vector<uint32_t> splatOrder(const TransitionSettings& transition, const LevelTable& levels);

struct MovingLevel {
  uint32_t level = 0;     // q (in the level table)
  uint32_t position = 0;  // p in the departure order
  double ta = 0.0;        // the voxel parameter of its voxels, eased
};

struct RecordRange {
  uint64_t first = 0;
  uint64_t count = 0;
};

struct TransitionState {
  uint32_t k = 0;
  double t = 0.0;
  double tPrime = 0.0;              // f(t)
  uint32_t departed = 0;            // positions [0, departed) have left their start
  uint32_t arrived = 0;             // positions [0, arrived) are at their destination
  std::vector<MovingLevel> moving;  // positions [arrived, departed), ascending position
  // Forward: the departed prefix; reverse: the not yet arrived suffix (still in the histogram or on their way).
  RecordRange splats;
  // Records [splats.first, splats.first + splatsAtDestination) have arrived (t_a = 1): forward,
  // the prefix [0, offsets[arrived]); reverse, none (the arrived are back in the grid).
  uint64_t splatsAtDestination = 0;
  // The levels q in [first, end) that the raycaster keeps in the grid: forward, those not
  // departed; reverse, those arrived. Empty when first == end.
  uint32_t raycastFirstLevel = 0;
  uint32_t raycastEndLevel = 0;
};

// The departed and arrived counts at t = k / 2^24, as transitionState decides them: in
// integers where the transition is exact (D10), else in doubles from t' = f(t).
MovedLevels movedLevelsAt(const TransitionSettings& transition, uint32_t k);

TransitionState transitionState(const TransitionSettings& transition, const std::vector<uint64_t>& offsets, uint32_t k);

// The raycaster's value thresholds for keeping levels [first, end) of an intensity or
// gradient table (§2.6): midway between the largest value attained below `first` and the
// smallest at or above it (-inf when nothing lies below), and likewise at `end` (+inf).
ValueRange keptValueBounds(const LevelTable& levels, uint32_t first, uint32_t end);

}  // namespace voltra::anim
