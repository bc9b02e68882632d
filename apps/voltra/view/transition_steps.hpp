// The transitions panel's arithmetic on t = k / 2^24: steps by whole k clamped to [0, 2^24],
// and playing at a speed in t per second over a frame's time, in integers so that every k
// stays reachable and a step of 1 is one step of t.
#pragma once

#include <cstdint>

namespace voltra::view {

// k + delta, clamped to [0, 2^24].
uint32_t steppedK(uint32_t k, int64_t delta);

// k after `frameMs` at `speed` (t per second; negative plays backwards), clamped; a frame
// advances at least one step while playing, so a slow speed still moves.
uint32_t playedK(uint32_t k, double speed, double frameMs);

}  // namespace voltra::view
