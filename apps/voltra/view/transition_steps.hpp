// The transitions panel's arithmetic on t = k / 2^24: steps by whole k clamped to [0, 2^24],
// playing at a speed in t per second over a frame's time, in integers so that every k
// stays reachable and a step of 1 is one step of t; and the jumps to the level borders.
#pragma once

#include <cstdint>
#include <optional>

#include "anim/transition.hpp"

namespace voltra::view {

// k + delta, clamped to [0, 2^24].
uint32_t steppedK(uint32_t k, int64_t delta);

// k after `frameMs` at `speed` (t per second; negative plays backwards), clamped; a frame
// advances at least one step while playing, so a slow speed still moves.
uint32_t playedK(uint32_t k, double speed, double frameMs);

// A level border is a k at which some level departs or arrives: the departed or arrived
// count at k differs from that at k - 1 (anim::movedLevelsAt, the renderers' own decision:
// departed iff t' > s_p, arrived iff t' >= e_p). direction > 0: the smallest border k' > k;
// direction < 0: the largest border k' < k; nullopt where there is none. Both counts only
// grow with k (f is increasing), so each is a binary search over k on that decision: exact
// in integers where the transition is (D10), and 25 evaluations at most.
std::optional<uint32_t> nextBorderK(const anim::TransitionSettings& transition, uint32_t k, int direction);

}  // namespace voltra::view
