#include "anim/stagger.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra::anim {
namespace {

// k (d + 1) (Q - 1) reaches 2^24 * 2^32 * 2^16: beyond 64 bits.
__extension__ using Wide = unsigned __int128;
constexpr Wide kSteps = Wide(1) << 24;

void requireLevels(int levels) {
  if (levels < 1) fail("a staggered transition needs at least one level, got ", levels);
}

double unitOf(int levels) { return levels > 1 ? double(levels - 1) : 1.0; }

}  // namespace

double voxelParameter(double t, double delay, double a) { return std::clamp(t * (delay + 1.0) - delay * a, 0.0, 1.0); }

double overlapOf(double delay, double aMax) { return aMax > 0.0 ? 1.0 - delay / aMax : 1.0; }

double delayForOverlap(double overlap, double aMax) { return (1.0 - overlap) * aMax; }

double stepsPerSubinterval(double delay) { return (kStepCount + delay) / (delay + 1.0); }

double maxDelay(uint32_t minSteps) {
  if (minSteps < 2 || minSteps > (1u << 24)) fail("animation.delay.min_steps: ", minSteps, ", must be in [2, 2^24]");
  return (kStepCount - double(minSteps)) / (double(minSteps) - 1.0);
}

double optimalDelay(int levels, uint32_t minSteps) {
  requireLevels(levels);
  return std::min(double(levels - 1), std::floor(maxDelay(minSteps)));
}

MovedLevels movedLevelsExact(uint32_t k, uint32_t delay, int levels) {
  requireLevels(levels);
  if (k > (1u << 24)) fail("t = k / 2^24 needs k <= 2^24, got ", k);
  const Wide d = delay, q = Wide(levels);
  if (levels == 1) {  // a = 0: departs at once, arrives at t = 1 / (d + 1)
    return {k > 0 ? 1u : 0u, Wide(k) * (d + 1) >= kSteps ? 1u : 0u};
  }
  // departed iff k (d + 1) (Q - 1) > d p 2^24; arrived iff k (d + 1) (Q - 1) >= (d p + Q - 1) 2^24.
  const Wide x = Wide(k) * (d + 1) * (q - 1);
  MovedLevels moved;
  if (delay == 0) {
    moved.departed = x > 0 ? uint32_t(levels) : 0u;
    moved.arrived = x >= (q - 1) * kSteps ? uint32_t(levels) : 0u;
    return moved;
  }
  const Wide unit = d * kSteps;
  moved.departed = uint32_t(std::min<Wide>(q, (x + unit - 1) / unit));  // #p with p unit < x
  const Wide need = (q - 1) * kSteps;
  moved.arrived = x < need ? 0u : uint32_t(std::min<Wide>(q, (x - need) / unit + 1));  // #p with p unit <= x - need
  return moved;
}

double scaledPositionParameter(double tPrime, double delay, int position, int levels) {
  if (levels == 1) return tPrime * (delay + 1.0);
  return tPrime * (delay + 1.0) * double(levels - 1) - delay * double(position);
}

double positionParameter(double tPrime, double delay, int position, int levels) {
  return std::clamp(scaledPositionParameter(tPrime, delay, position, levels) / unitOf(levels), 0.0, 1.0);
}

MovedLevels movedLevels(double tPrime, double delay, int levels) {
  requireLevels(levels);
  const double one = unitOf(levels);
  const auto u = [&](int p) { return scaledPositionParameter(tPrime, delay, p, levels); };
  // u falls with p, so each set is the prefix before the first position that fails.
  const auto countWhile = [&](auto holds) {
    int lo = 0, hi = levels;  // holds on [0, lo), fails on [hi, levels)
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (holds(u(mid)))
        lo = mid + 1;
      else
        hi = mid;
    }
    return uint32_t(lo);
  };
  return {countWhile([](double v) { return v > 0.0; }), countWhile([one](double v) { return v >= one; })};
}

uint64_t stepsOfLevel(uint32_t delay, int levels, int position) {
  requireLevels(levels);
  const Wide d = delay, q = Wide(levels), p = Wide(position);
  // s = d p / ((d + 1)(Q - 1)), e = (d p + Q - 1) / ((d + 1)(Q - 1)); Q = 1: [0, 1 / (d + 1)].
  const Wide denominator = levels > 1 ? (d + 1) * (q - 1) : d + 1;
  const Wide startNumerator = levels > 1 ? d * p * kSteps : 0;
  const Wide endNumerator = levels > 1 ? (d * p + q - 1) * kSteps : kSteps;
  const Wide first = (startNumerator + denominator - 1) / denominator;
  const Wide last = std::min<Wide>(endNumerator / denominator, kSteps);
  return last >= first ? uint64_t(last - first + 1) : 0;
}

}  // namespace voltra::anim
