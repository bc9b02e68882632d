#include "anim/transition.hpp"

#include <cmath>
#include <limits>

#include "anim/easing.hpp"
#include "anim/stagger.hpp"
#include "core/error.hpp"

namespace voltra::anim {

TransitionSettings resolveTransition(const AnimationSettings& settings, const LevelTable& levels) {
  if (levels.levelCount() == 0)
    fail(
        "animation: no voxel is animated (the transfer function and animation.select leave none), so there is "
        "nothing to stagger by \"",
        nameOf(levels.attribute), "\"");
  TransitionSettings transition;
  transition.attribute = levels.attribute;
  transition.order = settings.delay.order;
  transition.reverse = settings.reverse();
  transition.levels = levels.levelCount();
  transition.delay =
      settings.delay.value ? *settings.delay.value : optimalDelay(transition.levels, settings.delay.minSteps);
  if (!(transition.delay >= 0.0 && transition.delay <= 4294967295.0))
    fail("animation.delay.value: ", transition.delay, ", must be in [0, 2^32 - 1]");
  transition.integerDelay = transition.delay == std::floor(transition.delay);
  transition.easing = settings.easing;
  std::vector<uint64_t> departureCounts(levels.counts.size());
  for (int q = 0; q < transition.levels; ++q) departureCounts[std::size_t(transition.positionOf(q))] = levels.counts[q];
  switch (settings.ptf) {
    case PtfKind::kIdentity: transition.ptf = Ptf::identity(); break;
    case PtfKind::kCdf: transition.ptf = Ptf::fromCounts(departureCounts, settings.ptfUniformShare); break;
    case PtfKind::kPoints: {
      const Ptf drawn = Ptf::fromPoints(settings.ptfPoints);
      // Points are drawn for ascending order; descending uses their reflection (D12).
      transition.ptf = settings.delay.order == DelayOrder::kAscending ? drawn : drawn.reflected();
      break;
    }
  }
  return transition;
}

std::vector<uint64_t> splatLevelOffsets(const TransitionSettings& transition, const LevelTable& levels) {
  std::vector<uint64_t> offsets(std::size_t(transition.levels) + 1, 0);
  for (int q = 0; q < transition.levels; ++q) offsets[std::size_t(transition.positionOf(q)) + 1] = levels.counts[q];
  for (std::size_t p = 1; p < offsets.size(); ++p) offsets[p] += offsets[p - 1];
  return offsets;
}

std::vector<uint32_t> splatOrder(const TransitionSettings& transition, const LevelTable& levels) {
  std::vector<uint64_t> next = splatLevelOffsets(transition, levels);
  std::vector<uint32_t> order(levels.levelOfVoxel.size());
  for (std::size_t v = 0; v < levels.levelOfVoxel.size(); ++v) {
    order[next[std::size_t(transition.positionOf(int(levels.levelOfVoxel[v])))]++] = uint32_t(v);
  }
  return order;
}

MovedLevels movedLevelsAt(const TransitionSettings& transition, uint32_t k) {
  return transition.exact() ? movedLevelsExact(k, uint32_t(transition.delay), transition.levels)
                            : movedLevels(transition.ptf(double(k) / kStepCount), transition.delay, transition.levels);
}

TransitionState transitionState(const TransitionSettings& transition, const std::vector<uint64_t>& offsets,
                                uint32_t k) {
  if (offsets.size() != std::size_t(transition.levels) + 1)
    fail("splat level offsets of ", offsets.size(), " entries for ", transition.levels, " levels");
  TransitionState state;
  state.k = k;
  state.t = double(k) / kStepCount;
  state.tPrime = transition.ptf(state.t);
  const MovedLevels moved = movedLevelsAt(transition, k);
  state.departed = moved.departed;
  state.arrived = moved.arrived;
  for (uint32_t p = moved.arrived; p < moved.departed; ++p) {
    // Double precision here reaches (5.16)'s resolution (D11); a float t_a would lose a bit more.
    const double ta = positionParameter(state.tPrime, transition.delay, int(p), transition.levels);
    state.moving.push_back({uint32_t(transition.levelAt(int(p))), p, ease(transition.easing, ta)});
  }
  const uint64_t total = offsets.back();
  if (!transition.reverse) {
    state.splats = {0, offsets[moved.departed]};
    state.splatsAtDestination = offsets[moved.arrived];
  } else {
    state.splats = {offsets[moved.arrived], total - offsets[moved.arrived]};
  }
  // The kept positions as a level interval: a prefix of positions is a prefix of levels
  // ascending and a suffix descending.
  const uint32_t keptFirstPosition = transition.reverse ? 0 : moved.departed;
  const uint32_t keptEndPosition = transition.reverse ? moved.arrived : uint32_t(transition.levels);
  if (keptFirstPosition >= keptEndPosition) {
    state.raycastFirstLevel = state.raycastEndLevel = 0;
  } else if (transition.order == DelayOrder::kAscending) {
    state.raycastFirstLevel = keptFirstPosition;
    state.raycastEndLevel = keptEndPosition;
  } else {
    state.raycastFirstLevel = uint32_t(transition.levels) - keptEndPosition;
    state.raycastEndLevel = uint32_t(transition.levels) - keptFirstPosition;
  }
  return state;
}

ValueRange keptValueBounds(const LevelTable& levels, uint32_t first, uint32_t end) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto highestBelow = [&](uint32_t level) {
    double v = -kInf;
    for (uint32_t q = 0; q < level; ++q)
      if (levels.counts[q] > 0) v = std::max(v, levels.valueRanges[q].max);
    return v;
  };
  const auto lowestFrom = [&](uint32_t level) {
    double v = kInf;
    for (uint32_t q = level; q < uint32_t(levels.levelCount()); ++q)
      if (levels.counts[q] > 0) v = std::min(v, levels.valueRanges[q].min);
    return v;
  };
  const auto midway = [&](uint32_t level) {
    const double below = highestBelow(level), above = lowestFrom(level);
    if (below == -kInf) return -kInf;
    if (above == kInf) return kInf;
    return 0.5 * (below + above);
  };
  return {midway(first), midway(end)};
}

}  // namespace voltra::anim
