// The transitions panel's steps of t = k / 2^24 (apps/voltra/view/transition_steps.hpp).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "scene/animation_settings.hpp"
#include "view/transition_steps.hpp"

namespace voltra::view {
namespace {

TEST(ViewTransitionSteps, StepsClampToTheEndsOfT) {
  EXPECT_EQ(steppedK(0, -1), 0u);
  EXPECT_EQ(steppedK(5, 1), 6u);
  EXPECT_EQ(steppedK(kTransitionSteps - 3, 1 << 16), kTransitionSteps);
  EXPECT_EQ(steppedK(kTransitionSteps, 1), kTransitionSteps);
  EXPECT_EQ(steppedK(1 << 16, -(int64_t(1) << 16)), 0u);
}

TEST(ViewTransitionSteps, PlayingAdvancesBySpeedTimesTimeAndAtLeastOneStep) {
  // 0.1 t per second over 100 ms: 0.01 t = 167772.16 steps, rounded.
  EXPECT_EQ(playedK(0, 0.1, 100.0), 167772u);
  EXPECT_EQ(playedK(1000, -0.1, 100.0), 0u);
  EXPECT_EQ(playedK(7, 1e-12, 1.0), 8u);  // slower than a step a frame: still one step
  EXPECT_EQ(playedK(7, -1e-12, 1.0), 6u);
  EXPECT_EQ(playedK(7, 0.0, 100.0), 7u);
  EXPECT_EQ(playedK(7, 1e300, 1e300), kTransitionSteps);
  EXPECT_EQ(playedK(7, std::nan(""), 10.0), 7u);
}

anim::TransitionSettings staggered(int levels, double delay, anim::Ptf ptf = anim::Ptf::identity()) {
  anim::TransitionSettings settings;
  settings.levels = levels;
  settings.delay = delay;
  settings.integerDelay = delay == std::floor(delay);
  settings.ptf = std::move(ptf);
  return settings;
}

// Every k in (0, 2^24] whose departed or arrived count differs from k - 1's, by looking.
std::vector<uint32_t> bruteForceBorders(const anim::TransitionSettings& settings) {
  std::vector<uint32_t> borders;
  anim::MovedLevels last = anim::movedLevelsAt(settings, 0);
  for (uint32_t k = 1; k <= kTransitionSteps; ++k) {
    const anim::MovedLevels now = anim::movedLevelsAt(settings, k);
    if (now.departed != last.departed || now.arrived != last.arrived) borders.push_back(k);
    last = now;
  }
  return borders;
}

std::optional<uint32_t> expectedNext(const std::vector<uint32_t>& borders, uint32_t k) {
  for (uint32_t b : borders) {
    if (b > k) return b;
  }
  return std::nullopt;
}

std::optional<uint32_t> expectedPrevious(const std::vector<uint32_t>& borders, uint32_t k) {
  std::optional<uint32_t> found;
  for (uint32_t b : borders) {
    if (b < k) found = b;
  }
  return found;
}

// Q = 2, d = 1: [s_p, e_p] = [0, 1/2] and [1/2, 1]. Level 0 departs at k = 1 (t' > 0) and
// arrives at 2^23 (t' >= 1/2), level 1 departs one step later (t' > 1/2), arrives at 2^24.
TEST(ViewTransitionSteps, BordersOfTwoLevelsWrittenOut) {
  const anim::TransitionSettings two = staggered(2, 1.0);
  const uint32_t half = kTransitionSteps / 2;
  EXPECT_EQ(nextBorderK(two, 0, 1), 1u);
  EXPECT_EQ(nextBorderK(two, 1, 1), half);
  EXPECT_EQ(nextBorderK(two, half, 1), half + 1);
  EXPECT_EQ(nextBorderK(two, half + 1, 1), kTransitionSteps);
  EXPECT_EQ(nextBorderK(two, kTransitionSteps, 1), std::nullopt);
  EXPECT_EQ(nextBorderK(two, kTransitionSteps, -1), half + 1);
  EXPECT_EQ(nextBorderK(two, half, -1), 1u);
  EXPECT_EQ(nextBorderK(two, 1, -1), std::nullopt);
  EXPECT_EQ(nextBorderK(two, 0, -1), std::nullopt);
  EXPECT_EQ(nextBorderK(two, 5, 0), std::nullopt);
}

// Against every k looked at: integer delays (exact, D10) and a fractional delay and a drawn
// PTF (decided in doubles), at the borders, beside them, at the ends and at random k.
TEST(ViewTransitionSteps, NextAndPreviousBordersMatchBruteForce) {
  const std::vector<anim::TransitionSettings> cases = {
      staggered(1, 0.0),
      staggered(1, 3.0),
      staggered(3, 2.0),
      staggered(5, 4.0),
      staggered(4, 0.0),
      staggered(3, 1.5),
      staggered(4, 3.0, anim::Ptf::fromPoints({{0.0, 0.0}, {0.3, 0.6}, {1.0, 1.0}}))};
  std::mt19937 random(20);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const std::vector<uint32_t> borders = bruteForceBorders(cases[c]);
    ASSERT_FALSE(borders.empty());
    std::vector<uint32_t> ks = {0, 1, 2, kTransitionSteps - 1, kTransitionSteps};
    for (uint32_t b : borders) ks.insert(ks.end(), {b - 1, b, std::min(b + 1, kTransitionSteps)});
    for (int i = 0; i < 50; ++i) ks.push_back(random() % (kTransitionSteps + 1));
    for (uint32_t k : ks) {
      EXPECT_EQ(nextBorderK(cases[c], k, 1), expectedNext(borders, k)) << "k = " << k;
      EXPECT_EQ(nextBorderK(cases[c], k, -1), expectedPrevious(borders, k)) << "k = " << k;
    }
  }
}

}  // namespace
}  // namespace voltra::view
