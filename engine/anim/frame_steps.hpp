// The steps k (t = k / 2^24, D11) of an animation's frames: integers spaced as evenly as
// integers can be from k0 to k1, the first frame at k0 and the last at k1.
#pragma once

#include <cstdint>
#include <vector>

namespace voltra::anim {

// Frame i of `frames` is k0 + round(i (k1 - k0) / (frames - 1)), halves rounded up; one
// frame is k0. k1 < k0 plays backwards. Throws for frames < 1 or a k beyond 2^24.
std::vector<uint32_t> frameSteps(uint32_t k0, uint32_t k1, int64_t frames);

}  // namespace voltra::anim
