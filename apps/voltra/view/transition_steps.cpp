#include "view/transition_steps.hpp"

#include <algorithm>
#include <cmath>

#include "scene/animation_settings.hpp"

namespace voltra::view {

uint32_t steppedK(uint32_t k, int64_t delta) {
  return uint32_t(std::clamp<int64_t>(int64_t(k) + delta, 0, int64_t(kTransitionSteps)));
}

uint32_t playedK(uint32_t k, double speed, double frameMs) {
  if (speed == 0.0 || !std::isfinite(speed) || !std::isfinite(frameMs)) return k;
  const double steps = std::round(speed * std::max(frameMs, 0.0) * 1e-3 * double(kTransitionSteps));
  const double bounded = std::clamp(steps, -double(kTransitionSteps), double(kTransitionSteps));
  const int64_t delta = int64_t(bounded);
  return steppedK(k, delta != 0 ? delta : (speed > 0.0 ? 1 : -1));
}

namespace {

bool sameMoved(anim::MovedLevels a, anim::MovedLevels b) { return a.departed == b.departed && a.arrived == b.arrived; }

}  // namespace

std::optional<uint32_t> nextBorderK(const anim::TransitionSettings& transition, uint32_t k, int direction) {
  k = std::min(k, kTransitionSteps);
  const auto moved = [&](uint32_t at) { return anim::movedLevelsAt(transition, at); };
  if (direction > 0) {
    if (k == kTransitionSteps) return std::nullopt;
    // The first k' in (k, 2^24] whose counts differ from k's: the border (counts never fall).
    const anim::MovedLevels here = moved(k);
    if (sameMoved(moved(kTransitionSteps), here)) return std::nullopt;
    uint32_t lo = k, hi = kTransitionSteps;  // same at lo, different at hi
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      (sameMoved(moved(mid), here) ? lo : hi) = mid;
    }
    return hi;
  }
  if (direction < 0) {
    if (k == 0) return std::nullopt;
    // The largest border below k is the first k' whose counts equal those at k - 1.
    const anim::MovedLevels before = moved(k - 1);
    if (sameMoved(moved(0), before)) return std::nullopt;
    uint32_t lo = 0, hi = k - 1;  // different at lo, same at hi
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      (sameMoved(moved(mid), before) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::nullopt;
}

}  // namespace voltra::view
