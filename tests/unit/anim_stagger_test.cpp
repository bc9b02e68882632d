// Staggering against brute force written here: departed and arrived levels per level from
// the definition t_a > 0 and t_a = 1 with exact integers, at random (Q, d, k) and at every
// subinterval border; the optimal delay tiles [0, 1]; (5.16)-(5.18) and the 2^24 limit.
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "anim/stagger.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

__extension__ using Wide = __int128;
constexpr Wide kSteps = Wide(1) << 24;

// The sign of t_a's unclamped value t (d + 1) - d p / (Q - 1), times 2^24 (Q - 1) > 0.
Wide scaledParameter(uint32_t k, uint32_t d, int levels, int p) {
  if (levels == 1) return Wide(k) * (d + 1);
  return Wide(k) * (d + 1) * (levels - 1) - Wide(d) * p * kSteps;
}

MovedLevels bruteForce(uint32_t k, uint32_t d, int levels) {
  MovedLevels moved;
  const Wide one = levels == 1 ? kSteps : kSteps * (levels - 1);
  for (int p = 0; p < levels; ++p) {
    const Wide u = scaledParameter(k, d, levels, p);
    if (u > 0) ++moved.departed;
    if (u >= one) ++moved.arrived;
  }
  return moved;
}

void expectMoved(MovedLevels actual, MovedLevels expected, const std::string& what) {
  EXPECT_EQ(actual.departed, expected.departed) << what;
  EXPECT_EQ(actual.arrived, expected.arrived) << what;
}

TEST(AnimStagger, DepartedAndArrivedEqualBruteForceForRandomLevelsDelaysAndSteps) {
  std::mt19937 random(17);
  for (int trial = 0; trial < 3000; ++trial) {
    const int levels = 1 + int(random() % 300);
    const uint32_t d = trial % 3 == 0 ? uint32_t(levels - 1) : uint32_t(random() % 1000);
    const uint32_t k = uint32_t(random() % ((1u << 24) + 1));
    const std::string what = "Q " + std::to_string(levels) + " d " + std::to_string(d) + " k " + std::to_string(k);
    expectMoved(movedLevelsExact(k, d, levels), bruteForce(k, d, levels), what);
    // The double path agrees away from borders (where |u| is not tiny).
    const MovedLevels doubles = movedLevels(double(k) / kStepCount, double(d), levels);
    bool nearBorder = false;
    for (int p = 0; p < levels; ++p) {
      const double u = double(scaledParameter(k, d, levels, p)) / (double(kSteps) * std::max(1, levels - 1));
      nearBorder = nearBorder || std::abs(u) < 1e-9 || std::abs(u - 1.0) < 1e-9;
    }
    if (!nearBorder) expectMoved(doubles, bruteForce(k, d, levels), what + " (doubles)");
  }
}

TEST(AnimStagger, EverySubintervalBorderOf256LevelsIsExact) {
  // Q = 256, d = 255: s_q = q / 256 = k 2^-24 with k = q 2^16; at the border level q has not
  // departed yet and level q - 1 has just arrived.
  for (uint32_t q = 0; q <= 256; ++q) {
    const uint32_t k = q << 16;
    const MovedLevels at = movedLevelsExact(k, 255, 256);
    EXPECT_EQ(at.departed, std::min(q, 256u)) << q;
    EXPECT_EQ(at.arrived, q) << q;
    expectMoved(at, bruteForce(k, 255, 256), "border " + std::to_string(q));
    if (k > 0) expectMoved(movedLevelsExact(k - 1, 255, 256), bruteForce(k - 1, 255, 256), "before");
    if (q < 256) expectMoved(movedLevelsExact(k + 1, 255, 256), bruteForce(k + 1, 255, 256), "after");
    // The doubles decide the same at these exactly representable borders.
    expectMoved(movedLevels(double(k) / kStepCount, 255.0, 256), at, "doubles at border " + std::to_string(q));
  }
  // t = 2^-24 and 1 - 2^-24.
  expectMoved(movedLevelsExact(1, 255, 256), {1, 0}, "k = 1");
  expectMoved(movedLevelsExact((1u << 24) - 1, 255, 256), {256, 255}, "k = 2^24 - 1");
}

TEST(AnimStagger, OptimalDelayTilesTheUnitIntervalExactly) {
  for (const int levels : {2, 3, 5, 7, 100, 256, 4096}) {
    const uint32_t d = uint32_t(optimalDelay(levels, 257));
    ASSERT_EQ(d, uint32_t(levels - 1));
    EXPECT_EQ(overlapOf(d, levels - 1), 0.0);  // (5.18): no overlap, no gap
    // At most one level moves at a time, and none only where t is a border p / Q exactly.
    std::vector<uint32_t> ks;
    for (uint32_t k = 0; k <= (1u << 24); k += 4093) ks.push_back(k);
    for (int p = 0; p <= levels; ++p) {
      const uint32_t border = uint32_t((Wide(p) * kSteps) / levels);
      for (const uint32_t k : {border, border + 1}) {
        if (k <= (1u << 24)) ks.push_back(k);
      }
      if (border > 0) ks.push_back(border - 1);
    }
    for (const uint32_t k : ks) {
      const MovedLevels moved = movedLevelsExact(k, d, levels);
      const std::string what = "Q " + std::to_string(levels) + " k " + std::to_string(k);
      ASSERT_GE(moved.departed, moved.arrived) << what;
      ASSERT_LE(moved.departed - moved.arrived, 1u) << what;
      const bool atBorder = (Wide(k) * levels) % kSteps == 0;
      EXPECT_EQ(moved.departed == moved.arrived, atBorder) << what;
      if (atBorder) {
        EXPECT_EQ(uint64_t(moved.arrived), uint64_t(Wide(k) * levels / kSteps)) << what;
      }
    }
    expectMoved(movedLevelsExact(0, d, levels), {0, 0}, "t = 0");
    expectMoved(movedLevelsExact(1u << 24, d, levels), {uint32_t(levels), uint32_t(levels)}, "t = 1");
  }
}

TEST(AnimStagger, StepsPerLevelEqualABruteForceCountAndEquation516) {
  struct Case {
    uint32_t d;
    int levels, position;
  };
  for (const Case c : {Case{255, 256, 3}, Case{65535, 65536, 40000}, Case{7, 3, 1}, Case{4095, 4096, 4095}}) {
    uint64_t count = 0;  // k with s_p <= k / 2^24 <= e_p, i.e. 0 <= u_p <= 1 in the scaled form
    const Wide one = kSteps * (c.levels - 1);
    for (uint32_t k = 0; k <= (1u << 24); ++k) {
      const Wide u = scaledParameter(k, c.d, c.levels, c.position);
      count += u >= 0 && u <= one;
    }
    EXPECT_EQ(stepsOfLevel(c.d, c.levels, c.position), count) << c.d;
    EXPECT_LT(std::abs(double(count) - stepsPerSubinterval(c.d)), 1.0) << c.d;
  }
  // D11's resolution limit: 16-bit data with one level per value leaves 257 values of t per level.
  EXPECT_EQ(stepsOfLevel(65535, 65536, 12345), 257u);
}

TEST(AnimStagger, EquationsOfTheDelay) {
  // (5.17) solves (5.16) for d at n = n_min.
  for (const uint32_t minSteps : {2u, 3u, 257u, 4097u, 1u << 20}) {
    const double dMax = maxDelay(minSteps);
    EXPECT_NEAR(stepsPerSubinterval(dMax), double(minSteps), 1e-9 * minSteps);
  }
  EXPECT_THROW(maxDelay(1), Error);
  // D9: Q - 1 below the limit, floor(d_max) above it.
  EXPECT_EQ(optimalDelay(65536, 256), 65535.0);
  EXPECT_EQ(optimalDelay(65536, 257), 65534.0);  // d_max = 65535 - 1/256
  EXPECT_EQ(optimalDelay(65536, 4097), std::floor((kStepCount - 4097.0) / 4096.0));
  EXPECT_EQ(optimalDelay(1, 257), 0.0);
  // (5.18)/(5.19) are inverse; (5.14)/(5.15) at the subinterval ends.
  EXPECT_DOUBLE_EQ(delayForOverlap(overlapOf(37.0, 100.0), 100.0), 37.0);
  EXPECT_EQ(voxelParameter(0.0, 9.0, 0.0), 0.0);
  EXPECT_EQ(voxelParameter(0.1, 9.0, 0.0), 1.0);
  EXPECT_EQ(voxelParameter(1.0, 9.0, 1.0), 1.0);
  EXPECT_NEAR(voxelParameter(0.95, 9.0, 1.0), 0.5, 1e-12);
}

}  // namespace
}  // namespace voltra::anim
