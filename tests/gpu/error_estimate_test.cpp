// The error estimate against the true error: the RMSE (RGB) of the delivered image from the
// CPU double-precision reference at a converged step with no early termination, on three
// scenes (the accuracy anchor's blobs, Marschner-Lobb, the nucleon dataset), orthographic
// and perspective, shaded and unshaded, at every step from 4 to 1/8 with the default early
// termination; the aim: within a factor of 2. And --target-rmse's search on them.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "render/target_error.hpp"
#include "scene/output_precision.hpp"
#include "support/error_scenes.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

constexpr double kSteps[] = {4.0, 2.0, 1.0, 0.5, 0.25, 0.125};

double termOf(const render::ErrorEstimate& estimate, const char* name) {
  const render::SourceEstimate* source = estimate.source(name);
  return source ? source->size.rmse : 0.0;
}

using Case = std::tuple<int, bool, bool>;  // scene, perspective, shaded

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  const auto [scene, perspective, shaded] = info.param;
  return errorScenes()[scene].name + (perspective ? "_perspective" : "_orthographic") +
         (shaded ? "_shaded" : "_unshaded");
}

class EstimateAgainstTruth : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(EstimateAgainstTruth, IsWithinAFactorOfTwoAtEveryStepWithTheDefaultTermination) {
  const auto [index, perspective, shaded] = GetParam();
  const ErrorScene& errorScene = errorScenes()[index];
  TestScene test = buildScene(errorSceneDocument(errorScene, perspective, shaded));
  ASSERT_EQ(test.scene.earlyTermination, kDefaultEarlyTermination);
  const reference::ReferenceImage truth = convergedReference(test.scene, test.volume.volume);
  // Whether an estimate without the early-termination term would have failed at some step.
  bool needsTermination = false;
  // One renderer through the steps, as a viewer would change them: a variant compiled for
  // one step's half step is the next step's.
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  for (double step : kSteps) {
    renderer.setStep(step);
    renderer.setEarlyTermination(test.scene.earlyTermination);
    const render::Frame frame = renderer.render();
    const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
    const double trueRmse = rgbRmse(frame.rgba, truth);
    // The step's own error, against the same reference, with the rays continued.
    renderer.setEarlyTermination(std::nullopt);
    const double trueStepRmse = rgbRmse(renderer.render().rgba, truth);
    const double stepTerm = termOf(estimate, "step");
    const double terminated = termOf(estimate, "early_termination");
    std::printf(
        "%s step %-5g: true %.3g, estimated %.3g (ratio %.2f); step term %.3g vs %.3g without termination "
        "(ratio %.2f); early termination term %.3g\n",
        caseName({GetParam(), 0}).c_str(), step, trueRmse, estimate.rmse, estimate.rmse / trueRmse, stepTerm,
        trueStepRmse, stepTerm / trueStepRmse, terminated);
    ASSERT_GT(trueRmse, 1e-5) << "the error must stand well above float noise";
    EXPECT_LT(estimate.rmse, 2.0 * trueRmse) << "step " << step;
    EXPECT_GT(estimate.rmse, 0.5 * trueRmse) << "step " << step;
    EXPECT_LT(stepTerm, 2.0 * trueStepRmse) << "step " << step;
    EXPECT_GT(stepTerm, 0.5 * trueStepRmse) << "step " << step;
    // These scenes read no table and have no jitter: the step is the only other source,
    // so without the termination term the estimate would be the step term alone.
    ASSERT_EQ(estimate.sources.size(), 2u);
    needsTermination = needsTermination || stepTerm < 0.5 * trueRmse;
  }
  // On every scene rays reach the threshold, and at the fine steps the light they drop is
  // most of the error: dropping the term would fail the factor of 2 above.
  EXPECT_TRUE(needsTermination);
}

INSTANTIATE_TEST_SUITE_P(Scenes, EstimateAgainstTruth,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Bool(), ::testing::Bool()),
                         caseName);

// --target-rmse meets its target against the truth (at most 1.25 E) at no more than twice
// the samples of the cheapest setting of voltra study's grid (its steps, crossed with early
// termination off, 0.95, 0.99 and 0.999) whose true error meets it.
class TargetAgainstTruth : public GpuTest, public ::testing::WithParamInterface<int> {};

TEST_P(TargetAgainstTruth, MeetsTheTargetAtMostTwiceTheCheapestCost) {
  const ErrorScene& errorScene = errorScenes()[GetParam()];
  TestScene test = buildScene(errorSceneDocument(errorScene, false, true));
  // As `voltra render -o image.exr` starts: at the float output's threshold.
  resolveEarlyTermination(test.scene, OutputPrecision::kFloat);
  const reference::ReferenceImage truth = convergedReference(test.scene, test.volume.volume);
  struct GridPoint {
    double step;
    std::optional<double> termination;
    double rmse;
    uint64_t samples;
  };
  std::vector<GridPoint> grid;
  render::Renderer gridRenderer(context(), test.scene, test.volume.volume);
  for (double step : {4.0, 2.0, 1.0, 0.5, 0.25, 0.125, 0.0625}) {
    gridRenderer.setStep(step);
    for (std::optional<double> termination : {std::optional<double>(), std::optional<double>(0.95),
                                              std::optional<double>(0.99), std::optional<double>(0.999)}) {
      gridRenderer.setEarlyTermination(termination);
      const render::Frame frame = gridRenderer.render();
      grid.push_back({step, termination, rgbRmse(frame.rgba, truth), frame.samples});
    }
  }
  for (double target : errorScene.targets) {
    const GridPoint* cheapest = nullptr;
    for (const GridPoint& point : grid) {
      if (point.rmse <= target && (!cheapest || point.samples < cheapest->samples)) cheapest = &point;
    }
    ASSERT_NE(cheapest, nullptr) << "target " << target << " is beyond the grid";
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::TargetResult result = render::renderToTarget(renderer, test.scene.camera, {.rmse = target});
    const double achieved = rgbRmse(result.frame.rgba, truth);
    const Scene& chosen = renderer.scene();
    std::printf(
        "%s target %.3g: step %g, termination %g: estimated %.3g, achieved %.3g (%.2f E), %llu samples "
        "against the cheapest of the grid: step %g, termination %g, %.3g, %llu samples (ratio %.2f); "
        "%zu trials\n",
        errorScene.name.c_str(), target, chosen.step, chosen.earlyTermination.value_or(0.0), result.estimate.rmse,
        achieved, achieved / target, (unsigned long long)result.frame.samples, cheapest->step,
        cheapest->termination.value_or(0.0), cheapest->rmse, (unsigned long long)cheapest->samples,
        double(result.frame.samples) / double(cheapest->samples), result.trials.size());
    EXPECT_TRUE(result.met);
    EXPECT_LE(result.estimate.rmse, target);
    EXPECT_LE(achieved, 1.25 * target);
    EXPECT_LE(double(result.frame.samples), 2.0 * double(cheapest->samples));
    // The renderer is left at the chosen settings: the same image again.
    EXPECT_EQ(renderer.render().rgba, result.frame.rgba);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, TargetAgainstTruth, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& p) { return errorScenes()[p.param].name; });

}  // namespace
}  // namespace voltra::test
