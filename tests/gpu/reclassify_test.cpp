// Classification edits on a live renderer: after a new transfer function or window, the
// image matches the reference of the new classification, bricks that became visible are
// uploaded (re-packing the atlas when it is full) and bricks that became empty leave it.
#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

TransferFunction opaqueAbove(double threshold) {
  return TransferFunction({{0.0, {0.2, 0.5, 1.0, 0.0}}, {threshold, {0.2, 0.5, 1.0, 0.0}}, {1.0, {1.0, 0.7, 0.2, 0.6}}});
}

TEST_F(GpuTest, TransferFunctionChangesReplanBricksAndMatchTheReference) {
  for (const char* classification : {"post", "pre"}) {
    TestScene test = buildScene({{"volume", {{"generate", "sphere"}, {"size", {32, 32, 32}}}},
                                 {"brick_size", 8},
                                 {"classification", classification},
                                 {"shading", true},
                                 {"transfer_function", {{"points", {{0.0, 0.2, 0.5, 1.0, 0.0}, {0.5, 0.2, 0.5, 1.0, 0.0},
                                                                    {1.0, 1.0, 0.7, 0.2, 0.6}}}}},
                                 {"camera", {{"eye", {60, 40, 70}}, {"target", {16, 16, 16}}}}});
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const std::size_t initial = renderer.stats().bricksResident;
    // Wider: more bricks visible than the atlas has room for, so it re-packs.
    for (double threshold : {0.2, 0.6, 0.05}) {
      const TransferFunction tf = opaqueAbove(threshold);
      renderer.setTransferFunction(tf);
      Scene expectedScene = test.scene;
      expectedScene.transferFunction = tf;
      const std::string failure = checkImages(std::string("reclassify_") + classification, renderer.render(),
                                              reference::renderReference(expectedScene, test.volume.volume), 2.0 / 255, 0.5 / 255);
      EXPECT_TRUE(failure.empty()) << failure << " (threshold " << threshold << ")";
    }
    EXPECT_GT(renderer.stats().bricksResident, initial);
    renderer.setTransferFunction(opaqueAbove(0.9));
    EXPECT_LT(renderer.stats().bricksResident, initial);
  }
}

TEST_F(GpuTest, WindowChangesMatchTheReference) {
  TestScene test = buildScene({{"volume", {{"generate", "marschner-lobb"}, {"size", {33, 33, 33}}, {"type", "uint16"}}},
                               {"camera", {{"eye", {70, 50, 80}}, {"target", {16.5, 16.5, 16.5}}}}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  renderer.setWindow({20000.0, 50000.0});
  Scene expectedScene = test.scene;
  expectedScene.window = glm::dvec2(20000.0, 50000.0);
  const std::string failure = checkImages("rewindow", renderer.render(), reference::renderReference(expectedScene, test.volume.volume),
                                          2.0 / 255, 0.5 / 255);
  EXPECT_TRUE(failure.empty()) << failure;
}

}  // namespace
}  // namespace voltra::test
