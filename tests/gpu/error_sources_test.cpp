// Each source of the error estimate against what the reference says that source is:
// early termination against the CPU reference with and without it at the same step, the
// transfer table against the exact function, the pre-integration table against a finer
// one, jitter's noise against the spread of the reference over many seeds (and zero where
// the image cannot depend on the seed); the arithmetic that adds them up; and the renderer
// put back as it was.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "render/target_error.hpp"
#include "support/error_scenes.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

double termOf(const render::ErrorEstimate& estimate, const char* name) {
  const render::SourceEstimate* source = estimate.source(name);
  EXPECT_NE(source, nullptr) << name;
  return source ? source->size.rmse : 0.0;
}

double referenceRmse(const reference::ReferenceImage& a, const reference::ReferenceImage& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    for (int c = 0; c < 3; ++c) sum += std::pow(a.rgba[i][c] - b.rgba[i][c], 2);
  }
  return std::sqrt(sum / (3.0 * double(a.rgba.size())));
}

class ErrorSources : public GpuTest {};

TEST_F(ErrorSources, EarlyTerminationIsTheLightTheReferenceDropsAtTheThreshold) {
  TestScene test = buildScene(errorSceneDocument(errorScenes()[0], false, true));
  for (double step : {1.0, 0.25}) {
    Scene scene = test.scene;
    scene.step = step;
    render::Renderer renderer(context(), scene, test.volume.volume);
    const render::Frame frame = renderer.render();
    ASSERT_TRUE(render::anyRayTerminated(frame));
    const render::ErrorEstimate estimate = render::estimateError(renderer, frame, scene.camera);
    Scene continued = scene;
    continued.earlyTermination.reset();
    const double truth = referenceRmse(reference::renderReference(scene, test.volume.volume),
                                       reference::renderReference(continued, test.volume.volume));
    const double term = termOf(estimate, "early_termination");
    std::printf("step %g: early termination term %.4g, reference with and without it %.4g (ratio %.3f)\n", step, term,
                truth, term / truth);
    EXPECT_GT(truth, 1e-4);
    EXPECT_NEAR(term, truth, 0.01 * truth) << "step " << step;
  }
  // No ray reaches a threshold of 1 short of an opaque sample: a zero term, and no extra render.
  Scene never = test.scene;
  never.earlyTermination = 1.0;
  render::Renderer renderer(context(), never, test.volume.volume);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, never.camera);
  EXPECT_FALSE(render::anyRayTerminated(frame));
  EXPECT_EQ(termOf(estimate, "early_termination"), 0.0);
  EXPECT_EQ(estimate.source("early_termination")->extraGpuMs, 0.0);
}

TEST_F(ErrorSources, TableTermIsTheTableAgainstTheExactFunction) {
  json document = errorSceneDocument(errorScenes()[1], false, false);
  document["early_termination"] = false;
  document["step"] = 0.5;
  document["lut_size"] = 32;
  document["transfer_evaluation"] = "table";
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  ASSERT_FALSE(renderer.variant().exactTransfer);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
  Scene exact = test.scene;
  exact.transferEvaluation = TransferEvaluation::kExact;
  const double truth = referenceRmse(reference::renderReference(test.scene, test.volume.volume),
                                     reference::renderReference(exact, test.volume.volume));
  const double term = termOf(estimate, "table");
  std::printf("32-entry table: term %.4g, reference against the exact function %.4g (ratio %.3f)\n", term, truth,
              term / truth);
  EXPECT_GT(truth, 1e-4);
  EXPECT_LT(term, 1.5 * truth);
  EXPECT_GT(term, truth / 1.5);
  // Where the exact function is evaluated, no table is read, and there is no table term.
  render::Renderer exactRenderer(context(), exact, test.volume.volume);
  const render::ErrorEstimate none = render::estimateError(exactRenderer, exactRenderer.render(), exact.camera);
  EXPECT_EQ(none.source("table"), nullptr);
}

TEST_F(ErrorSources, PreintegrationTableTermIsTheTableAgainstAFinerOne) {
  json document = errorSceneDocument(errorScenes()[1], false, false);
  document["early_termination"] = false;
  document["classification"] = "preintegrated";
  document["preintegration_size"] = 16;
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
  Scene finer = test.scene;
  finer.preintegrationSize = 256;
  const double truth = referenceRmse(reference::renderReference(test.scene, test.volume.volume),
                                     reference::renderReference(finer, test.volume.volume));
  const double term = termOf(estimate, "preintegration_table");
  std::printf("16-entry pre-integration table: term %.4g, reference against 256 entries %.4g (ratio %.3f)\n", term,
              truth, term / truth);
  EXPECT_GT(truth, 1e-4);
  EXPECT_LT(term, 1.5 * truth);
  EXPECT_GT(term, truth / 1.5);
}

TEST_F(ErrorSources, JitterTermIsTheNoiseOfOneSeed) {
  json document = errorSceneDocument(errorScenes()[0], false, false);
  document["early_termination"] = false;
  document["jitter"] = true;
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
  // The noise of the seed's image: its distance from the mean over many seeds.
  constexpr int kSeeds = 24;
  std::vector<reference::ReferenceImage> images;
  for (int k = 0; k < kSeeds; ++k) {
    Scene seeded = test.scene;
    seeded.jitterSeed = uint32_t(k);
    images.push_back(reference::renderReference(seeded, test.volume.volume));
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < images[0].rgba.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      double mean = 0.0;
      for (const auto& image : images) mean += image.rgba[i][c] / kSeeds;
      for (const auto& image : images) sum += std::pow(image.rgba[i][c] - mean, 2);
      count += kSeeds - 1;  // the sample variance's denominator
    }
  }
  const double noise = std::sqrt(sum / double(count));
  const double term = termOf(estimate, "jitter");
  std::printf("jitter at step 1: term %.4g, the reference's spread over %d seeds %.4g (ratio %.3f)\n", term, kSeeds,
              noise, term / noise);
  EXPECT_GT(noise, 1e-4);
  EXPECT_LT(term, 1.25 * noise);
  EXPECT_GT(term, noise / 1.25);

  // A constant medium gives the same image for any offset: no noise.
  json constant = {{"volume", {{"generate", "constant"}, {"size", {8, 8, 8}}, {"value", 1.0}}},
                   {"window", {0.0, 1.0}},
                   {"step", 0.5},
                   {"jitter", true},
                   {"early_termination", false},
                   {"transfer_function", {{"points", {{0.0, 0.8, 0.4, 0.2, 0.3}, {1.0, 0.8, 0.4, 0.2, 0.3}}}}},
                   {"camera", {{"projection", "orthographic"}, {"eye", {4, 4, 100}}, {"target", {4, 4, 4}}}},
                   {"image", {{"width", 8}, {"height", 8}}}};
  TestScene flat = buildScene(constant);
  render::Renderer flatRenderer(context(), flat.scene, flat.volume.volume);
  const render::ErrorEstimate flatEstimate =
      render::estimateError(flatRenderer, flatRenderer.render(), flat.scene.camera);
  EXPECT_LT(termOf(flatEstimate, "jitter"), 1e-6);
}

TEST_F(ErrorSources, JitteredEstimateIsWithinAFactorOfTwoOfTheTruth) {
  json document = errorSceneDocument(errorScenes()[0], false, true);
  document["jitter"] = true;
  TestScene test = buildScene(document);
  const reference::ReferenceImage truth = convergedReference(test.scene, test.volume.volume);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  for (double step : {2.0, 1.0, 0.5, 0.25}) {
    renderer.setStep(step);
    const render::Frame frame = renderer.render();
    const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
    const double trueRmse = rgbRmse(frame.rgba, truth);
    std::printf("jittered step %g: true %.3g, estimated %.3g (ratio %.2f), of which noise %.3g\n", step, trueRmse,
                estimate.rmse, estimate.rmse / trueRmse, termOf(estimate, "jitter"));
    EXPECT_LT(estimate.rmse, 2.0 * trueRmse) << "step " << step;
    EXPECT_GT(estimate.rmse, 0.5 * trueRmse) << "step " << step;
  }
}

// Every source changes the renderer for one render; afterwards it renders the same frame.
TEST_F(ErrorSources, RendererIsPutBackAsItWas) {
  json document = errorSceneDocument(errorScenes()[1], true, true);
  document["classification"] = "preintegrated";
  document["preintegration_size"] = 64;
  document["jitter"] = true;
  document["jitter_seed"] = 7;
  document["step"] = 0.75;
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const RaycastVariant variant = renderer.variant();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
  for (const char* name : {"early_termination", "step", "table", "preintegration_table", "jitter"})
    EXPECT_NE(estimate.source(name), nullptr) << name;
  EXPECT_EQ(estimate.step, 0.375);
  EXPECT_TRUE(renderer.variant() == variant);
  EXPECT_EQ(renderer.scene().step, 0.75);
  EXPECT_EQ(renderer.scene().jitterSeed, 7u);
  EXPECT_EQ(renderer.scene().lutSize, test.scene.lutSize);
  EXPECT_EQ(renderer.render().rgba, frame.rgba);
}

// A splat budget's term is exact: the frame against a renderer built without the budget.
TEST_F(ErrorSources, SplatBudgetTermIsTheFrameAgainstEverySplat) {
  json document = json::parse(R"({
    "volume": {"generate": "blobs", "size": [16, 16, 16]}, "render_mode": "hybrid",
    "hybrid": {"axis": "x", "index": 8}, "early_termination": false,
    "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.3, 0.2, 0.4, 1, 0.1], [1, 1, 0.8, 0.3, 0.7]]},
    "camera": {"eye": [40, 30, 50], "target": [8, 8, 8], "fov_deg": 30},
    "image": {"width": 64, "height": 64}})");
  const TestScene all = buildScene(document);
  document["splats"] = {{"budget", 150}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);
  render::Renderer everySplat(context(), all.scene, test.volume.volume);
  const render::Frame truthFrame = everySplat.render();
  ASSERT_GT(truthFrame.splatsDrawn, 2 * frame.splatsDrawn);
  double sum = 0.0;
  for (std::size_t i = 0; i < frame.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) sum += std::pow(double(frame.rgba[i + c]) - double(truthFrame.rgba[i + c]), 2);
  const double truth = std::sqrt(sum / (0.75 * double(frame.rgba.size())));
  EXPECT_GT(truth, 1e-3);
  EXPECT_NEAR(termOf(estimate, "splat_budget"), truth, 1e-9);
  EXPECT_EQ(renderer.scene().splats.budget, 150);
  EXPECT_EQ(renderer.render().rgba, frame.rgba);
  const render::ErrorEstimate without = render::estimateError(everySplat, truthFrame, all.scene.camera);
  EXPECT_EQ(without.source("splat_budget"), nullptr);
}

// The estimate adds signed terms per value and noise in quadrature; checked on numbers
// whose sums are known.
TEST(ErrorTerms, AddSignedTermsPerValueAndNoiseInQuadrature) {
  EXPECT_DOUBLE_EQ(render::richardsonFactor(2.0, 2.0), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(render::richardsonFactor(0.5, 2.0), -1.0 / 3.0);
  EXPECT_DOUBLE_EQ(render::richardsonFactor(2.0, 1.0), 2.0);
  const std::vector<float> a = {0.5f, 0.25f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  const std::vector<float> b = {0.25f, 0.25f, 0.5f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f};
  const render::ErrorTerm difference = render::scaledDifference(a, b, 2.0);
  EXPECT_EQ(difference, (render::ErrorTerm{0.5, 0.0, 1.0, -1.0, 0.0, 0.0}));  // alpha is left out
  const render::ErrorTerm other = {0.5, 0.0, -1.0, 1.0, 0.0, 0.0};
  const render::ErrorTerm noise = {0.0, 0.0, 0.0, 0.0, 3.0, 4.0};
  const render::ErrorSize sum = render::combinedSize({&difference, &other}, &noise);
  // Sums 1, 0, 0, 0 and noise 3 and 4: squares 1 + 9 + 16 over 6 values.
  EXPECT_DOUBLE_EQ(sum.rmse, std::sqrt(26.0 / 6.0));
  EXPECT_DOUBLE_EQ(sum.maxAbs, 4.0);
  EXPECT_DOUBLE_EQ(render::sizeOf(difference).rmse, std::sqrt(2.25 / 6.0));
  EXPECT_DOUBLE_EQ(render::sizeOf(difference).maxAbs, 1.0);
}

TEST(TargetSearch, MovesTheThresholdTenfoldUntilItsTermFits) {
  // The term scales as the transmittance left at the threshold.
  EXPECT_EQ(render::tighterThreshold(0.99, 6e-4, 5e-4), 0.999);         // predicted 6e-5
  EXPECT_EQ(render::tighterThreshold(0.99, 6e-4, 7e-6), 0.9999);        // predicted 6e-6
  EXPECT_EQ(render::tighterThreshold(0.99, 6e-4, 1e-6), std::nullopt);  // off
  EXPECT_EQ(render::tighterThreshold(0.95, 6e-4, 1e-4), 0.999);         // 0.99 would leave 1.2e-4
  // And loosened where the target leaves room: 2e-5 at 0.9999 is about 2e-3 at 0.99.
  EXPECT_EQ(render::looserThreshold(0.9999, 2e-5, 5e-3), 0.99);
  EXPECT_EQ(render::looserThreshold(0.9999, 2e-5, 5e-4), 0.999);
  EXPECT_EQ(render::looserThreshold(0.9999, 2e-5, 1e-4), 0.9999);
}

}  // namespace
}  // namespace voltra::test
