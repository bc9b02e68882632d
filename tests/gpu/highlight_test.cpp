// Linking (docs/transitions.md): the trajectories' neighbourhood tinted wherever its voxels
// are drawn. The mask here is the brute-force set of the voxels the splat table shows whose
// centres lie in the sphere (computed from the volume, not from the transition model); the
// raycast equals the CPU reference tinting that set, and a frozen transition, whose splats
// replace the raycast voxel for voxel, keeps that image at every t: the raycaster and the
// splats tint the same voxels the same way.
#include <gtest/gtest.h>

#include <vector>

#include "plan/classification_tables.hpp"
#include "plan/transition_plan.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/exact_split_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"
#include "volume/splat_visibility.hpp"

namespace voltra::test {
namespace {

const glm::dvec3 kCentre{3.5, 4.5, 4.0};
constexpr double kDiameter = 5.0;
const nlohmann::json kHighlight = {{"color", {1.0, 0.0, 1.0}}, {"strength", 0.8}};

// Frozen: every voxel's destination is its grid position, and no trajectory lines are drawn.
nlohmann::json highlightedTransition(const char* interpolation) {
  nlohmann::json document = exactSplitScene();
  document["interpolation"] = interpolation;
  document["shading"] = true;
  document["animation"] = {{"delay", {{"attribute", "z"}, {"value", 1}}}, {"frozen", true}};
  document["trajectories"] = {
      {"select", {{"sphere", {{"centre", {kCentre.x, kCentre.y, kCentre.z}}, {"diameter", kDiameter}}}}},
      {"highlight", kHighlight}};
  return document;
}

VoxelMask bruteForceMask(const TestScene& test) {
  const Volume& volume = test.volume.volume;
  const ClassificationTables tables = bakeClassificationTables(test.scene, volume);
  std::vector<glm::ivec3> inside;
  const glm::ivec3 dims = volume.dims();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const glm::ivec3 i(x, y, z);
        if (!shownAsSplat(tables.splatLut, tables.window, volume.rawValueAt(i))) continue;
        if (glm::length(glm::dvec3(i) + 0.5 - kCentre) <= 0.5 * kDiameter) inside.push_back(i);
      }
  return voxelMask(inside);
}

reference::ReferenceImage tintedReference(const TestScene& test) {
  Scene pure = test.scene;
  pure.animation.reset();
  pure.renderMode = RenderMode::kRaycast;
  const reference::ReferenceHighlight highlight{bruteForceMask(test), {{1.0, 0.0, 1.0}, 0.8}};
  return reference::renderReference(pure, test.volume.volume, pure.camera, nullptr, &highlight);
}

TEST_F(GpuTest, TheNeighbourhoodIsTintedInTheRaycastAsTheReferenceTintsIt) {
  for (const char* interpolation : {"nearest", "trilinear"}) {
    TestScene test = buildScene(highlightedTransition(interpolation));
    const VoxelMask mask = bruteForceMask(test);
    ASSERT_GT(mask.values.size(), 0u);
    const ClassificationTables tables = bakeClassificationTables(test.scene, test.volume.volume);
    const TransitionModel model = buildTransition(test.scene, test.volume.volume, tables);
    EXPECT_EQ(model.highlight.origin, mask.origin) << interpolation;
    EXPECT_EQ(model.highlight.extent, mask.extent) << interpolation;
    EXPECT_EQ(model.highlight.values, mask.values) << interpolation;

    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::Frame frame = renderer.render();  // t = 0: the raycast alone
    EXPECT_EQ(frame.splatsDrawn, 0u);
    const std::string failure =
        checkImages(std::string("highlight ") + interpolation, frame, tintedReference(test), 2.0 / 255.0, 0.5 / 255.0);
    EXPECT_TRUE(failure.empty()) << failure;

    // The tint shows: the same scene without it differs where the sphere's voxels are seen.
    nlohmann::json plain = highlightedTransition(interpolation);
    plain["trajectories"].erase("highlight");
    TestScene untinted = buildScene(plain);
    render::Renderer without(context(), untinted.scene, untinted.volume.volume);
    EXPECT_GT(maxDifference(frame, without.render()), 0.1) << interpolation;
  }
}

TEST_F(GpuTest, FrozenSplatsOfTheNeighbourhoodAreTintedAsTheRaycast) {
  TestScene test = buildScene(highlightedTransition("nearest"));
  const reference::ReferenceImage expected = tintedReference(test);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  std::size_t splats = 0;
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    renderer.setAnimationStep(uint32_t(t * double(kTransitionSteps)));
    const render::Frame frame = renderer.render();
    splats += frame.splatsDrawn;
    const std::string failure =
        checkImages("frozen highlight t=" + std::to_string(t), frame, expected, 2.0 / 255.0, 0.5 / 255.0);
    EXPECT_TRUE(failure.empty()) << failure;
  }
  EXPECT_GT(splats, 0u);
}

}  // namespace
}  // namespace voltra::test
