// The transitions panel's steps of t = k / 2^24 (apps/voltra/view/transition_steps.hpp).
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

}  // namespace
}  // namespace voltra::view
