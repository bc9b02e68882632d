// The viewer's refinement policy (apps/voltra/view/refinement_policy.hpp): stages from the
// time since input, levels from measured times and the budget.
#include <limits>

#include <gtest/gtest.h>

#include "view/refinement_policy.hpp"

namespace voltra::view {
namespace {

// Levels of a 768 x 768 window divided by 1, 2, 3, 4.
std::vector<RenderLevelTiming> levels768() {
  return {{.pixels = 768.0 * 768}, {.pixels = 384.0 * 384}, {.pixels = 256.0 * 256}, {.pixels = 192.0 * 192}};
}

TEST(ViewRefinement, NothingMeasuredStartsAtTheCoarsestLevel) {
  EXPECT_EQ(levelForBudget(levels768(), 80.0), 3);
  EXPECT_LT(predictedMs(levels768(), 0), 0.0);
}

TEST(ViewRefinement, PredictionsScaleTheNearestMeasuredLevelByPixels) {
  auto levels = levels768();
  levels[3].ms = 10.0;
  EXPECT_DOUBLE_EQ(predictedMs(levels, 0), 160.0);  // 16 times the pixels
  EXPECT_DOUBLE_EQ(predictedMs(levels, 1), 40.0);
  EXPECT_EQ(levelForBudget(levels, 80.0), 1);
  levels[1].ms = 90.0;                             // measured slower than predicted: the next level down
  EXPECT_DOUBLE_EQ(predictedMs(levels, 2), 40.0);  // from level 1, the nearest: 90 * 4 / 9
  EXPECT_EQ(levelForBudget(levels, 80.0), 2);
  levels[0].ms = 70.0;
  EXPECT_EQ(levelForBudget(levels, 80.0), 0);
  EXPECT_EQ(levelForBudget(levels, 1.0), 3);  // nothing fits: the coarsest
}

TEST(ViewRefinement, StagesFollowTheTimeSinceInput) {
  RefinementPolicy policy;
  RefinementInputs inputs{
      .msSinceInput = 20.0, .fullFrameCurrent = true, .accumulated = 4, .jitter = true, .levels = levels768()};
  EXPECT_EQ(nextStep(inputs, policy).stage, Stage::kInteractive);
  EXPECT_EQ(nextStep(inputs, policy).level, 3);
  inputs.msSinceInput = policy.stillMs;
  inputs.fullFrameCurrent = false;
  EXPECT_EQ(nextStep(inputs, policy).stage, Stage::kFull);
  EXPECT_EQ(nextStep(inputs, policy).level, 0);
  inputs.fullFrameCurrent = true;
  inputs.accumulated = 1;
  EXPECT_EQ(nextStep(inputs, policy).stage, Stage::kAccumulate);
  inputs.accumulated = policy.maxAccumulated;
  EXPECT_EQ(nextStep(inputs, policy).stage, Stage::kIdle);
  inputs.accumulated = 1;
  inputs.jitter = false;  // without jitter every frame is the same: nothing to average
  EXPECT_EQ(nextStep(inputs, policy).stage, Stage::kIdle);
}

TEST(ViewRefinement, RunningTimesMoveTowardsMeasurements) {
  EXPECT_DOUBLE_EQ(smoothedMs(-1.0, 30.0, 0.5), 30.0);
  EXPECT_DOUBLE_EQ(smoothedMs(30.0, 50.0, 0.5), 40.0);
  EXPECT_DOUBLE_EQ(smoothedMs(30.0, 50.0, 1.0), 50.0);
}

TEST(ViewRefinement, CoarserLevelsDrawAtMostFourSplatsPerPixel) {
  EXPECT_EQ(levelSplatBudget(std::nullopt, {768, 768}, 1), std::nullopt);  // the full frame: all
  EXPECT_EQ(levelSplatBudget(5000, {768, 768}, 1), 5000);
  EXPECT_EQ(levelSplatBudget(std::nullopt, {384, 300}, 2), 4 * 384 * 300);
  EXPECT_EQ(levelSplatBudget(5000, {384, 300}, 2), 5000);  // the scene's smaller budget holds
  EXPECT_EQ(levelSplatBudget(1 << 30, {96, 96}, 8), 4 * 96 * 96);
  EXPECT_EQ(levelSplatBudget(std::nullopt, {1 << 16, 1 << 16}, 2), std::numeric_limits<int>::max());
}

}  // namespace
}  // namespace voltra::view
