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

}  // namespace voltra::view
