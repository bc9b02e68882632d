#include "anim/frame_steps.hpp"

#include "core/error.hpp"
#include "scene/animation_settings.hpp"

namespace voltra::anim {

std::vector<uint32_t> frameSteps(uint32_t k0, uint32_t k1, int64_t frames) {
  if (frames < 1) fail("an animation needs at least one frame (", frames, " asked for)");
  if (k0 > kTransitionSteps || k1 > kTransitionSteps) fail("frameSteps: k0 ", k0, ", k1 ", k1, " beyond 2^24");
  std::vector<uint32_t> steps(std::size_t(frames), k0);
  if (frames == 1) return steps;
  // Exact in 64 bits: |2 i (k1 - k0)| <= 2 * 2^24 * frames, and frames is far below 2^38.
  const int64_t span = int64_t(k1) - int64_t(k0), intervals = frames - 1;
  for (int64_t i = 0; i < frames; ++i) {
    const int64_t twice = 2 * i * span + intervals;  // round half up: floor((2 i span + n) / 2n)
    int64_t quotient = twice / (2 * intervals);
    if (twice % (2 * intervals) != 0 && twice < 0) --quotient;  // floor for negative spans
    steps[std::size_t(i)] = uint32_t(int64_t(k0) + quotient);
  }
  return steps;
}

}  // namespace voltra::anim
