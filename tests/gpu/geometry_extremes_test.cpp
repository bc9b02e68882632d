// Splats and lines where the rules get hard: splats across the image border (a point is
// clipped by its centre), behind the eye, at the device's largest point size, under a budget
// of one; splats and lines in one layer with the raycast; the outputs finite and as the
// reference says.
#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "support/geometry_reference.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

const nlohmann::json kTransfer = nlohmann::json::parse(
    R"({"points": [[0, 0, 0, 0, 0], [0.3, 0.2, 0.3, 0.9, 0.02], [0.7, 0.9, 0.7, 0.3, 0.4], [1, 1, 1, 1, 0.8]]})");

void expectMatchesReference(gpu::Context& context, const std::string& name, const nlohmann::json& document) {
  TestScene test = buildScene(document);
  render::Renderer renderer(context, test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  for (float v : frame.rgba) ASSERT_TRUE(std::isfinite(v)) << name;
  const reference::ReferenceImage expected =
      geometryReference(test.scene, test.volume.volume, devicePointRules(context));
  const std::string failure = checkImages(name, frame, expected, 2.0 / 255.0, 0.5 / 255.0);
  EXPECT_TRUE(failure.empty()) << failure;
}

TEST_F(GpuTest, SplatsAcrossTheImageBorderFollowTheClippingRules) {
  // The volume's box straddles the left and top borders: splats whose centres lie outside
  // draw nothing, however much of their square would reach in.
  expectMatchesReference(context(), "splats_across_the_border",
                         {{"volume", {{"generate", "sphere"}, {"size", {12, 12, 12}}}},
                          {"render_mode", "splats"},
                          {"transfer_function", kTransfer},
                          {"camera",
                           {{"projection", "orthographic"},
                            {"eye", {11, 1, 40}},
                            {"target", {11, 1, 6}},
                            {"up", {0, 1, 0}},
                            {"ortho_height", 14}}},
                          {"image", {{"width", 48}, {"height", 48}}}});
}

TEST_F(GpuTest, SplatsBehindTheEyeAreClipped) {
  expectMatchesReference(context(), "splats_around_the_eye",
                         {{"volume", {{"generate", "sphere"}, {"size", {12, 12, 12}}}},
                          {"render_mode", "splats"},
                          {"transfer_function", kTransfer},
                          {"camera", {{"eye", {6, 6, 6}}, {"target", {12, 7, 6}}, {"fov_deg", 100}}},
                          {"image", {{"width", 48}, {"height", 48}}}});
}

TEST_F(GpuTest, HugeSplatsClampToTheDevicesLargestPoint) {
  expectMatchesReference(context(), "huge_splats",
                         {{"volume", {{"generate", "sphere"}, {"size", {6, 6, 6}}}},
                          {"render_mode", "splats"},
                          {"splats", {{"size", 64}}},
                          {"transfer_function", kTransfer},
                          {"camera", {{"eye", {3, 3, 9}}, {"target", {3, 3, 3}}, {"fov_deg", 60}}},
                          {"image", {{"width", 48}, {"height", 48}}}});
}

TEST_F(GpuTest, ABudgetOfOneSplatStaysFiniteAndAsTheReference) {
  // About one splat of a thousand drawn, standing for all with an exponent near 1000:
  // opacities saturate to 1, nothing overflows.
  expectMatchesReference(context(), "budget_of_one",
                         {{"volume", {{"generate", "sphere"}, {"size", {12, 12, 12}}}},
                          {"render_mode", "splats"},
                          {"splats", {{"budget", 1}}},
                          {"transfer_function", kTransfer},
                          {"camera", {{"eye", {30, 25, 40}}, {"target", {6, 6, 6}}, {"fov_deg", 35}}},
                          {"image", {{"width", 48}, {"height", 48}}}});
}

TEST_F(GpuTest, SplatsAndLinesShareTheLayerWithTheRaycast) {
  nlohmann::json document = nlohmann::json::parse(R"({
    "volume": {"generate": "sphere", "size": [12, 12, 12]}, "render_mode": "hybrid",
    "hybrid": {"axis": "x", "index": 6},
    "lines": {"polylines": [{"points": [[0, 0, 0], [12, 12, 12], [12, 0, 12]]}]},
    "camera": {"eye": [30, 25, 40], "target": [6, 6, 6]}, "image": {"width": 48, "height": 48}})");
  document["transfer_function"] = kTransfer;
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  for (float v : frame.rgba) ASSERT_TRUE(std::isfinite(v));
  EXPECT_EQ(frame.linesDrawn, 2u);
  EXPECT_EQ(frame.splatsDrawn, splattedVoxelCount(test.scene, test.volume.volume));
  for (const char* pass : {"clear", "splats", "lines", "raycast", "composite", "readback"}) {
    bool found = false;
    for (const render::PassTime& p : frame.passes) found = found || p.name == pass;
    EXPECT_TRUE(found) << "the frame has no " << pass << " pass";
  }
}

}  // namespace
}  // namespace voltra::test
