// Staggered departure (thesis §5.3, eq. 5.12-5.21; transitions E2, E3, D9-D11). Levels leave
// in departure order: position p = q ascending, Q - 1 - q descending, so (5.15)'s 1 - a is
// a = p / (Q - 1) of the position. A level moves while t' (the PTF of t) runs through its
// subinterval [s_p, e_p] = [d a / (d + 1), (d a + 1) / (d + 1)]: it has departed iff
// t' > s_p and arrived iff t' >= e_p, so departed and arrived levels are prefixes of the
// departure order. For t = k / 2^24, an integer delay and the identity PTF that is decided
// exactly in integers; otherwise in doubles from the same expression as t_a.
#pragma once

#include <cstdint>

namespace voltra::anim {

constexpr double kStepCount = 16777216.0;  // n_max = 2^24 (E1: uniform steps k / 2^24 in [0, 1])

// (5.14): clamp(t (d + 1) - d a, 0, 1); (5.15) is this with 1 - a.
double voxelParameter(double t, double delay, double a);
// (5.18) o = 1 - d / a_max, and its inverse (5.19) d = (1 - o) a_max. With D3, a_max = Q - 1.
double overlapOf(double delay, double aMax);
double delayForOverlap(double overlap, double aMax);
// (5.16) n = (n_max + d) / (d + 1), the thesis's count of t values per subinterval.
double stepsPerSubinterval(double delay);
// (5.17) d_max = (n_max - n_min) / (n_min - 1) (E2: not (5.21)'s n_min); n_min >= 2.
double maxDelay(uint32_t minSteps);
// D9 with E3: min(Q - 1, floor(d_max)): Q - 1 tiles [0, 1] exactly with the Q subintervals;
// the floor keeps the delay an integer, so the exact decision applies (and n stays >= n_min).
double optimalDelay(int levels, uint32_t minSteps);

// Levels of the departure order (positions [0, departed) and [0, arrived)) that have
// departed and arrived.
struct MovedLevels {
  uint32_t departed = 0;
  uint32_t arrived = 0;
};
// D10 exactly: t = k / 2^24 (k <= 2^24), integer delay d, Q levels.
MovedLevels movedLevelsExact(uint32_t k, uint32_t delay, int levels);
// (5.14) unclamped for departure position p of Q, scaled by Q - 1 (Q > 1) so that the
// products stay exact in doubles where they can: t' (d + 1) (Q - 1) - d p. Q = 1: t' (d + 1).
double scaledPositionParameter(double tPrime, double delay, int position, int levels);
// The same decision in doubles for any t' in [0, 1] and delay >= 0, from the scaled
// parameter u_p: departed iff u_p > 0, arrived iff u_p >= Q - 1 (1 when Q = 1).
MovedLevels movedLevels(double tPrime, double delay, int levels);
// t_a of departure position p, clamped to [0, 1], from the same scaled parameter.
double positionParameter(double tPrime, double delay, int position, int levels);

// The exact number of k in [0, 2^24] with s_p <= k / 2^24 <= e_p (integer delay): the
// distinct t a level sees while moving, ends included. (5.16) differs from it by < 1.
uint64_t stepsOfLevel(uint32_t delay, int levels, int position);

}  // namespace voltra::anim
