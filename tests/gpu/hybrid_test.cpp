// The hybrid's promise: each voxel drawn by exactly one renderer. With one voxel per pixel,
// nearest reconstruction, flat 1-pixel splats, an orthographic axis view and step 1, a
// hybrid split at every plane of every axis gives the pure raycast's image; the splats drawn
// are the region's visible voxels. Then compositing: a splat behind a semi-transparent slab
// is attenuated by it in the default "in_ray" mode (as the reference), and not in "over".
#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "support/exact_split_scene.hpp"
#include "support/geometry_reference.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

TEST_F(GpuTest, HybridSplitsDrawEveryVoxelExactlyOnce) {
  nlohmann::json pure = exactSplitScene();
  pure.erase("splats");
  TestScene raycastOnly = buildScene(pure);
  render::Renderer raycaster(context(), raycastOnly.scene, raycastOnly.volume.volume);
  const render::Frame expected = raycaster.render();
  double coverage = 0.0;
  for (std::size_t i = 3; i < expected.rgba.size(); i += 4)
    coverage += expected.rgba[i] > 0.0 && expected.rgba[i - 1] > 0.0;
  ASSERT_GT(coverage, 0.0);
  int splatsSeen = 0;
  for (const char* axis : {"x", "y", "z"}) {
    for (int index = 0; index <= 8; ++index) {
      nlohmann::json document = exactSplitScene();
      document["render_mode"] = "hybrid";
      document["hybrid"] = {{"axis", axis}, {"index", index}};
      TestScene test = buildScene(document);
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      const render::Frame frame = renderer.render();
      EXPECT_LE(maxDifference(frame, expected), 1e-6) << "axis " << axis << " index " << index;
      EXPECT_EQ(frame.splatsDrawn, splattedVoxelCount(test.scene, test.volume.volume)) << axis << index;
      splatsSeen += int(frame.splatsDrawn);
    }
  }
  EXPECT_GT(splatsSeen, 100);
}

TEST_F(GpuTest, InRaySplatsAreAttenuatedByTheVolumeInFront) {
  // Splats (z below 4) behind a semi-transparent raycast slab (z from 4), seen from +z.
  nlohmann::json document = exactSplitScene();
  document["render_mode"] = "hybrid";
  document["hybrid"] = {{"axis", "z"}, {"index", 4}};
  document["image"] = {{"width", 32}, {"height", 32}};
  document["interpolation"] = "trilinear";
  document["splats"] = {{"kernel", "gaussian"}};
  document["camera"] = {{"eye", {6, 5, 30}}, {"target", {4, 4, 4}}, {"fov_deg", 25}};
  TestScene inRay = buildScene(document);
  render::Renderer inRayRenderer(context(), inRay.scene, inRay.volume.volume);
  const render::Frame inRayFrame = inRayRenderer.render();
  const reference::ReferenceImage expected =
      geometryReference(inRay.scene, inRay.volume.volume, devicePointRules(context()));
  const std::string failure = checkImages("hybrid_in_ray", inRayFrame, expected, 2.0 / 255.0, 0.5 / 255.0);
  EXPECT_TRUE(failure.empty()) << failure;

  document["compositing"] = "over";
  TestScene over = buildScene(document);
  render::Renderer overRenderer(context(), over.scene, over.volume.volume);
  const render::Frame overFrame = overRenderer.render();
  // Over the raycast, the splats behind the slab are not attenuated by it: brighter.
  const ImageError difference = compareImages(overFrame, expected);
  EXPECT_GT(difference.maxAbs, 0.05) << "compositing over should differ where splats lie behind the slab";
  double brighter = 0.0;
  for (std::size_t i = 0; i < overFrame.rgba.size(); ++i) brighter += overFrame.rgba[i] - inRayFrame.rgba[i];
  EXPECT_GT(brighter, 0.0);
}

}  // namespace
}  // namespace voltra::test
