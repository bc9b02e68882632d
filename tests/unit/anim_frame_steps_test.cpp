// The steps k of `voltra animate`'s frames against their definition, checked in exact
// integers: k_i - k0 - i (k1 - k0) / (N - 1) lies in (-1/2, 1/2] (halves round up), the
// first is k0, the last k1.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "anim/frame_steps.hpp"
#include "core/error.hpp"
#include "scene/animation_settings.hpp"

namespace voltra::anim {
namespace {

TEST(AnimFrameSteps, EvenlySpacedIntegersFromTheFirstToTheLast) {
  std::mt19937 random(19);
  std::uniform_int_distribution<uint32_t> step(0, kTransitionSteps);
  std::uniform_int_distribution<int> count(2, 400);
  for (int trial = 0; trial < 500; ++trial) {
    // Every fifth range is empty; every seventh spans a few steps only, with more frames than steps.
    const uint32_t k0 = step(random);
    const uint32_t k1 = trial % 5 == 0   ? k0
                        : trial % 7 == 0 ? std::min(k0 + uint32_t(trial % 13), kTransitionSteps)
                                         : step(random);
    const int frames = trial % 7 == 0 ? int(k1 - k0) + 2 : count(random);
    const std::vector<uint32_t> steps = frameSteps(k0, k1, frames);
    ASSERT_EQ(steps.size(), std::size_t(frames));
    EXPECT_EQ(steps.front(), k0);
    EXPECT_EQ(steps.back(), k1);
    const int64_t n = frames - 1, span = int64_t(k1) - int64_t(k0);
    for (int64_t i = 0; i < frames; ++i) {
      // 2 n (k_i - ideal) = 2 n (k_i - k0) - 2 i span, in (-n, n].
      const int64_t offset = 2 * n * (int64_t(steps[std::size_t(i)]) - int64_t(k0)) - 2 * i * span;
      ASSERT_GT(offset, -n) << "k0 " << k0 << " k1 " << k1 << " frames " << frames << " i " << i;
      ASSERT_LE(offset, n) << "k0 " << k0 << " k1 " << k1 << " frames " << frames << " i " << i;
      if (i > 0) {
        const int64_t gap = int64_t(steps[std::size_t(i)]) - int64_t(steps[std::size_t(i - 1)]);
        EXPECT_TRUE(span >= 0 ? gap >= 0 : gap <= 0) << "monotone";
      }
    }
  }
}

TEST(AnimFrameSteps, TheWholeRangeOneFrameAndTheLimits) {
  EXPECT_EQ(frameSteps(0, kTransitionSteps, 5),
            (std::vector<uint32_t>{0, 1u << 22, 1u << 23, 3u << 22, kTransitionSteps}));
  EXPECT_EQ(frameSteps(kTransitionSteps, 0, 3), (std::vector<uint32_t>{kTransitionSteps, 1u << 23, 0}));
  EXPECT_EQ(frameSteps(0, 3, 3), (std::vector<uint32_t>{0, 2, 3}));  // 1.5 rounds up
  EXPECT_EQ(frameSteps(3, 0, 3), (std::vector<uint32_t>{3, 2, 0}));  // -1.5 rounds up too
  EXPECT_EQ(frameSteps(7, 900, 1), std::vector<uint32_t>{7});
  EXPECT_THROW(frameSteps(0, 1, 0), Error);
  EXPECT_THROW(frameSteps(0, kTransitionSteps + 1, 2), Error);
}

}  // namespace
}  // namespace voltra::anim
