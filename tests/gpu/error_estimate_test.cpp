// The error estimate against the true error: the RMSE of the delivered image (RGB) from
// the CPU reference at a converged step, on smooth data (Marschner-Lobb) and on a real
// dataset (nucleon). The aim: within a factor of 2.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

double rgbRmse(const render::Frame& frame, const reference::ReferenceImage& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.rgba.size(); ++i) {
    for (int c = 0; c < 3; ++c) sum += std::pow(frame.rgba[4 * i + c] - truth.rgba[i][c], 2);
  }
  return std::sqrt(sum / (3.0 * truth.rgba.size()));
}

class ErrorEstimateTest : public GpuTest, public ::testing::WithParamInterface<std::tuple<const char*, double>> {};

TEST_P(ErrorEstimateTest, IsWithinAFactorOfTwoOfTheTrueError) {
  const auto [dataset, step] = GetParam();
  json volume = std::string(dataset) == "nucleon"
                    ? json{{"file", sharedDataPath("nucleon/nucleon.raw")}, {"dims", {41, 41, 41}}, {"type", "uint8"}}
                    : json{{"generate", "marschner-lobb"}, {"size", {41, 41, 41}}};  // named marschner_lobb
  const json document = {{"volume", volume},
                         {"step", step},
                         {"early_termination", false},
                         {"shading", true},
                         {"transfer_function",
                          {{"points",
                            {{0.0, 0.1, 0.2, 0.9, 0.0},
                             {0.25, 0.1, 0.3, 1.0, 0.0},
                             {0.5, 0.3, 0.8, 0.6, 0.15},
                             {0.75, 1.0, 0.6, 0.2, 0.4},
                             {1.0, 1.0, 1.0, 0.9, 0.9}}}}},
                         {"camera", {{"eye", {90, 70, 100}}, {"target", {20.5, 20.5, 20.5}}, {"fov_deg", 30}}},
                         {"image", {{"width", 32}, {"height", 32}}}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const render::ErrorEstimate estimate = render::estimateError(renderer, frame, test.scene.camera);

  Scene converged = test.scene;
  converged.step = 1.0 / 32.0;
  const double truth = rgbRmse(frame, reference::renderReference(converged, test.volume.volume));
  std::printf("%s step %.2f: estimated RMSE %.3g, true %.3g (ratio %.2f), extra %.1f ms\n", dataset, step,
              estimate.rmse, truth, estimate.rmse / truth, estimate.extraMs);
  EXPECT_GT(truth, 1e-4) << "the step must leave an error well above float noise";
  EXPECT_LT(estimate.rmse, 2.0 * truth) << dataset << " step " << step << ": estimate " << estimate.rmse << " true "
                                        << truth;
  EXPECT_GT(estimate.rmse, 0.5 * truth) << dataset << " step " << step << ": estimate " << estimate.rmse << " true "
                                        << truth;
  EXPECT_GT(estimate.extraMs, 0.0);
  // The renderer is back at its step: the same frame again.
  const render::Frame again = renderer.render();
  EXPECT_EQ(again.rgba, frame.rgba);
}

INSTANTIATE_TEST_SUITE_P(Data, ErrorEstimateTest,
                         ::testing::Combine(::testing::Values("marschner_lobb", "nucleon"),
                                            ::testing::Values(1.0, 0.5)),
                         [](const auto& instance) {
                           const double step = std::get<1>(instance.param);
                           return std::string(std::get<0>(instance.param)) + (step == 1.0 ? "_step_1" : "_step_0_5");
                         });

}  // namespace
}  // namespace voltra::test
