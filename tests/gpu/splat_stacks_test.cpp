// Stacks of splats at rest in the histogram (plan/splat_stacks.hpp, shaders/splat_stack.vert):
// a transition between the volume and the 2D histogram, either way, drawn with those voxels as
// stacks gives the frames of the same splats drawn one by one, for the unsorted blend,
// weighted OIT and compositing over.
// The unsorted blend and over are exact where stacks of different colours do not overlap
// (here: three values far apart on the intensity axis), OIT everywhere. Seen from behind the
// histogram, splats in flight cross stacks of other values, where the order of the two
// matters: stacks drawn after the splats in flight (forward) or before them (reverse) fail
// there by 0.05 to 0.17. A new classification brings its own stacks.
#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "support/exact_split_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

constexpr uint32_t kSteps = 1u << 24;

enum class View {
  kOblique,
  kFaceOn,  // degree 1, the histogram seen face-on
  kBehind,  // from behind the histogram plane, through its stacks towards the volume
};

struct Case {
  const char* name;
  const char* blend;
  const char* compositing;
  bool highlight;  // a tinted neighbourhood: stacks of two colours at one place (OIT only)
  bool reverse;    // from the histogram into the volume
  View view;
};

nlohmann::json camera(View view) {
  const auto look = [](nlohmann::json eye, nlohmann::json target) {
    return nlohmann::json{{"eye", eye}, {"target", target}, {"up", {0, 1, 0}}, {"fov_deg", 45}};
  };
  switch (view) {
    case View::kOblique: return look({40, 25, 45}, {10, 6, 6});
    case View::kFaceOn: return look({13, 6, 45}, {13, 6, 0});
    case View::kBehind: return look({45, 20, -30}, {12, 6, 3});
  }
  return {};
}

nlohmann::json stackScene(const Case& c, bool stacked) {
  nlohmann::json document = exactSplitScene();
  document["volume"] = {{"generate", "blobs"}, {"size", {12, 12, 12}}, {"type", "uint8"}};
  document["window"] = {0, 255};
  document["interpolation"] = "trilinear";
  document["step"] = 0.5;
  document["shading"] = false;
  document["splats"] = {{"kernel", "gaussian"}, {"blend", c.blend}, {"stacks", stacked}, {"reuse_arrived", false}};
  document["compositing"] = c.compositing;
  document["animation"] = {{"from", c.reverse ? "histogram2d" : "volume"},
                           {"to", c.reverse ? "volume" : "histogram2d"},
                           {"degree", c.view == View::kFaceOn ? 1 : 3},
                           {"delay", {{"attribute", "z"}, {"value", "optimal"}}}};
  if (c.highlight) {
    document["trajectories"] = {{"select", {{"sphere", {{"centre", {6, 6, 6}}, {"diameter", 7}}}}},
                                {"highlight", true}};
  }
  document["camera"] = camera(c.view);
  document["image"] = {{"width", 96}, {"height", 64}, {"background", {0, 0, 0, 1}}};
  return document;
}

// Three nested shells of 100, 180 and 250 on 0: their bins lie 80 of 256 apart on the
// histogram's intensity axis (3.7 voxels on its 12-voxel plane), wider than a splat (2.5).
void makeThreeValues(Volume& volume) {
  const glm::ivec3 dims = volume.dims();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const double r = glm::length(glm::dvec3(x, y, z) + 0.5 - glm::dvec3(dims) / 2.0);
        volume.setRawValue(volume.index(x, y, z), r < 2.5 ? 250.0 : r < 4.0 ? 180.0 : r < 5.5 ? 100.0 : 0.0);
      }
}

class SplatStacks : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(SplatStacks, GiveTheFramesOfTheirSplatsDrawnOneByOne) {
  TestScene test = buildScene(stackScene(GetParam(), true));
  const TestScene plain = buildScene(stackScene(GetParam(), false));
  ASSERT_TRUE(test.scene.splats.stacks);
  ASSERT_FALSE(plain.scene.splats.stacks);
  makeThreeValues(test.volume.volume);
  render::Renderer stacking(context(), test.scene, test.volume.volume);
  render::Renderer drawing(context(), plain.scene, test.volume.volume);
  for (const double t : {0.0, 0.3, 0.6, 0.85, 1.0}) {
    const uint32_t k = uint32_t(std::llround(t * kSteps));
    stacking.setAnimationStep(k);
    drawing.setAnimationStep(k);
    const render::Frame a = stacking.render();
    const render::Frame b = drawing.render();
    SCOPED_TRACE(testing::Message() << "t = " << t);
    EXPECT_EQ(a.splatsDrawn, b.splatsDrawn);
    EXPECT_EQ(b.splatStacks, 0u);
    // At rest in the histogram: the arrived (forward), those not yet departed (reverse).
    const double rest = GetParam().reverse ? 1.0 - t : t;
    if (rest == 0.0) {
      EXPECT_EQ(a.splatStacks, 0u);
    }
    if (rest == 1.0) {  // every voxel, in far fewer places and values
      EXPECT_LT(4 * a.splatStacks, a.splatsDrawn) << a.splatStacks;
    }
    if (rest > 0.5) {
      EXPECT_GT(a.splatStacks, 0u);
    }
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    // A float blend errs by ~1e-7 per splat, the closed form of a stack of n by ~1e-7 n (n <= ~100 here).
    EXPECT_LT(maxDifference(a, b), 2e-5);
    if (GetParam().highlight) {
      EXPECT_GT(a.linesDrawn, 0u);
    }
  }
}

// A new transfer function (a viewer's edit) or step (an error estimate's half step)
// re-classifies: the stacks are those of the new classification, the frame a renderer's
// built with it.
TEST_F(GpuTest, SplatStacksFollowANewClassification) {
  const Case unsorted{"unsorted", "unsorted", "in_ray", false, false, View::kOblique};
  TestScene before = buildScene(stackScene(unsorted, true));
  nlohmann::json edited = stackScene(unsorted, true);
  edited["transfer_function"] = {{"points", {{0, 0, 0, 0, 0}, {0.3, 1, 0.2, 0.1, 0.1}, {1, 0.2, 1, 0.4, 0.9}}}};
  edited["step"] = 0.25;
  const TestScene after = buildScene(edited);
  render::Renderer changed(context(), before.scene, before.volume.volume);
  render::Renderer built(context(), after.scene, before.volume.volume);
  for (const double t : {1.0, 0.6}) {
    const uint32_t k = uint32_t(std::llround(t * kSteps));
    changed.setAnimationStep(k);
    const std::size_t stacksBefore = changed.render().splatStacks;
    changed.setTransferFunction(after.scene.transferFunction);
    changed.setStep(0.25);
    built.setAnimationStep(k);
    const render::Frame a = changed.render();
    const render::Frame b = built.render();
    SCOPED_TRACE(testing::Message() << "t = " << t);
    EXPECT_GT(stacksBefore, 0u);
    EXPECT_GT(a.splatStacks, 0u);
    EXPECT_EQ(a.splatStacks, b.splatStacks);
    EXPECT_EQ(a.splatsDrawn, b.splatsDrawn);
    EXPECT_LT(maxDifference(a, b), 1e-6);
    changed.setTransferFunction(before.scene.transferFunction);
    changed.setStep(0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(Blends, SplatStacks,
                         ::testing::Values(Case{"unsorted", "unsorted", "in_ray", false, false, View::kOblique},
                                           Case{"weighted_oit", "weighted_oit", "in_ray", false, false, View::kOblique},
                                           Case{"weighted_oit_highlight", "weighted_oit", "in_ray", true, false,
                                                View::kOblique},
                                           Case{"over", "unsorted", "over", false, false, View::kOblique},
                                           Case{"reverse_unsorted", "unsorted", "in_ray", false, true, View::kOblique},
                                           Case{"reverse_over", "unsorted", "over", false, true, View::kOblique},
                                           Case{"straight", "unsorted", "in_ray", false, false, View::kFaceOn},
                                           Case{"reverse_straight", "unsorted", "in_ray", false, true, View::kFaceOn},
                                           Case{"behind", "unsorted", "in_ray", false, false, View::kBehind},
                                           Case{"reverse_behind", "unsorted", "in_ray", false, true, View::kBehind},
                                           Case{"behind_over", "unsorted", "over", false, false, View::kBehind}),
                         [](const auto& instance) { return std::string(instance.param.name); });

}  // namespace
}  // namespace voltra::test
