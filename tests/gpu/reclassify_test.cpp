// Classification edits on a live renderer: after a new transfer function or window, the
// image matches the reference of the new classification, bricks that became visible are
// uploaded (re-packing the atlas when it is full) and bricks that became empty leave it.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

TransferFunction opaqueAbove(double threshold) {
  return TransferFunction(
      {{0.0, {0.2, 0.5, 1.0, 0.0}}, {threshold, {0.2, 0.5, 1.0, 0.0}}, {1.0, {1.0, 0.7, 0.2, 0.6}}});
}

TEST_F(GpuTest, TransferFunctionChangesReplanBricksAndMatchTheReference) {
  // A slot per brick uploads and re-packs; the whole volume's slot rewrites the page table
  // (and, pre-classified, refills the slot).
  for (const char* slots : {"per_brick", "whole_volume"})
    for (const char* classification : {"post", "pre"}) {
      SCOPED_TRACE(std::string(slots) + " " + classification);
      TestScene test =
          buildScene({{"volume", {{"generate", "sphere"}, {"size", {32, 32, 32}}}},
                      {"brick_size", 8},
                      {"atlas_slots", slots},
                      {"classification", classification},
                      {"shading", true},
                      {"transfer_function",
                       {{"points", {{0.0, 0.2, 0.5, 1.0, 0.0}, {0.5, 0.2, 0.5, 1.0, 0.0}, {1.0, 1.0, 0.7, 0.2, 0.6}}}}},
                      {"camera", {{"eye", {60, 40, 70}}, {"target", {16, 16, 16}}}}});
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      const std::size_t initial = renderer.stats().bricksResident;
      const auto initialBytes = renderer.stats().deviceBytes;
      // Wider: more bricks visible than the atlas has room for, so it re-packs.
      for (double threshold : {0.2, 0.6, 0.05}) {
        const TransferFunction tf = opaqueAbove(threshold);
        renderer.setTransferFunction(tf);
        Scene expectedScene = test.scene;
        expectedScene.transferFunction = tf;
        const std::string failure =
            checkImages(std::string("reclassify_") + classification, renderer.render(),
                        reference::renderReference(expectedScene, test.volume.volume), 2.0 / 255, 0.5 / 255);
        EXPECT_TRUE(failure.empty()) << failure << " (threshold " << threshold << ")";
      }
      EXPECT_GT(renderer.stats().bricksResident, initial);
      renderer.setTransferFunction(opaqueAbove(0.9));
      EXPECT_LT(renderer.stats().bricksResident, initial);
      if (std::string(slots) == "whole_volume") {
        EXPECT_EQ(renderer.stats().deviceBytes, initialBytes);
      }
    }
}

TEST_F(GpuTest, WindowChangesMatchTheReference) {
  TestScene test = buildScene({{"volume", {{"generate", "marschner-lobb"}, {"size", {33, 33, 33}}, {"type", "uint16"}}},
                               {"camera", {{"eye", {70, 50, 80}}, {"target", {16.5, 16.5, 16.5}}}}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  renderer.setWindow({20000.0, 50000.0});
  Scene expectedScene = test.scene;
  expectedScene.window = glm::dvec2(20000.0, 50000.0);
  const std::string failure =
      checkImages("rewindow", renderer.render(), reference::renderReference(expectedScene, test.volume.volume),
                  2.0 / 255, 0.5 / 255);
  EXPECT_TRUE(failure.empty()) << failure;
}

// The exact transfer function's variant follows the classification: a step that is not a
// power of two reads the table, a function with more pieces unrolls more ramps; each
// switch matches the reference, and switching back reuses the earlier pipeline.
TEST_F(GpuTest, StepAndTransferChangesSwitchBetweenExactAndTable) {
  TestScene test = buildScene({{"volume", {{"generate", "marschner-lobb"}, {"size", {33, 33, 33}}}},
                               {"shading", true},
                               {"camera", {{"eye", {70, 50, 80}}, {"target", {16.5, 16.5, 16.5}}}}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  ASSERT_TRUE(renderer.variant().exactTransfer);
  EXPECT_EQ(renderer.variant().stepExponent, -1);
  auto matches = [&](const char* name) {
    const std::string failure =
        checkImages(name, renderer.render(), reference::renderReference(renderer.scene(), test.volume.volume),
                    2.0 / 255, 0.5 / 255);
    EXPECT_TRUE(failure.empty()) << failure;
  };
  const render::Frame first = renderer.render();
  renderer.setStep(0.3);
  EXPECT_FALSE(renderer.variant().exactTransfer);
  matches("step_0.3_table");
  renderer.setStep(0.25);
  EXPECT_TRUE(renderer.variant().exactTransfer);
  EXPECT_EQ(renderer.variant().stepExponent, -2);
  matches("step_0.25_exact");
  renderer.setStep(0.5);
  const render::Frame again = renderer.render();
  EXPECT_EQ(again.rgba, first.rgba) << "the same variant renders the same image";
  renderer.setTransferFunction(opaqueAbove(0.3));
  EXPECT_EQ(renderer.variant().alphaRamps, 1);
  matches("one_ramp");
  std::vector<ControlPoint> saw;
  for (int i = 0; i <= 6; ++i) saw.push_back({i / 6.0, {0.9, 0.5 + 0.05 * i, 0.2, i % 2 ? 0.5 : 0.05}});
  renderer.setTransferFunction(TransferFunction(saw));
  EXPECT_EQ(renderer.variant().alphaRamps, 8);
  EXPECT_EQ(renderer.variant().colorRamps, 1);
  matches("six_ramps");
}

// "exact" where it is not possible is refused, and the renderer keeps what it had.
TEST_F(GpuTest, ExactTransferRefusesAStepItCannotCorrect) {
  TestScene test =
      buildScene({{"volume", {{"generate", "sphere"}, {"size", {16, 16, 16}}}}, {"transfer_evaluation", "exact"}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  EXPECT_THROW(renderer.setStep(0.3), Error);
  EXPECT_EQ(renderer.scene().step, 0.5);
  EXPECT_TRUE(renderer.variant().exactTransfer);
  test.scene.step = 0.3;
  try {
    render::Renderer refused(context(), test.scene, test.volume.volume);
    FAIL() << "a step of 0.3 voxels cannot be corrected exactly";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("power of two"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voltra::test
