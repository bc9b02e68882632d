// A transition's arrived splats reused between frames (render/arrived_splats.hpp): the plan
// the splat pass follows, and frames that equal, to the bit, a renderer that draws every
// splat of the range each frame, through a sequence that adds arrivals, changes the camera,
// steps back, changes the transfer function and ends with every voxel arrived.
#include <gtest/gtest.h>

#include <cstring>

#include "render/arrived_splats.hpp"
#include "render/renderer.hpp"
#include "support/exact_split_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

constexpr uint32_t kSteps = 1u << 24;

shader::GeometryParams someParams(float eyeX) {
  shader::GeometryParams p{};
  p.eye = {eyeX, 1.0f, 2.0f};
  p.imageSize = {64.0f, 32.0f};
  return p;
}

TEST(ArrivedSplatsPlan, AppendsNewArrivalsAndStartsAnewWhenTheFrameChanges) {
  render::ArrivedSplats arrived;
  const shader::GeometryParams a = someParams(1.0f), b = someParams(2.0f);
  // Nothing arrived: nothing to keep, and nothing is remembered.
  EXPECT_FALSE(arrived.plan(a, 0, 0).use);
  render::ArrivedPlan plan = arrived.plan(a, 0, 100);
  EXPECT_TRUE(plan.use && plan.clear);
  EXPECT_EQ(plan.drawFrom, 0u);
  plan = arrived.plan(a, 0, 250);
  EXPECT_TRUE(plan.use && !plan.clear);
  EXPECT_EQ(plan.drawFrom, 100u);
  EXPECT_EQ(plan.end, 250u);
  EXPECT_EQ(plan.reused(), 100u);
  plan = arrived.plan(a, 0, 250);  // the same frame again: nothing new to draw
  EXPECT_TRUE(!plan.clear && plan.drawFrom == 250u);
  plan = arrived.plan(b, 0, 250);  // another camera
  EXPECT_TRUE(plan.clear && plan.drawFrom == 0u);
  plan = arrived.plan(b, 0, 120);  // a step back: the image holds voxels that have not arrived
  EXPECT_TRUE(plan.clear && plan.drawFrom == 0u);
  EXPECT_FALSE(arrived.plan(b, 0, 0).use);
  plan = arrived.plan(b, 0, 130);  // a frame without arrivals in between leaves the image as it was
  EXPECT_TRUE(!plan.clear && plan.drawFrom == 120u);
  // The same count from another start of the drawn range holds other records.
  plan = arrived.plan(b, 10, 120);
  EXPECT_TRUE(plan.clear && plan.first == 10u && plan.drawFrom == 10u && plan.end == 130u && plan.reused() == 0u);
  arrived.invalidate();  // new splats
  EXPECT_TRUE(arrived.plan(b, 0, 130).clear);
}

// Gaussian splats that overlap (the blend order shows), trajectory lines drawn after them
// into the same layer, a perspective view of the volume and its 2D histogram.
nlohmann::json sequenceScene(const char* blend) {
  nlohmann::json document = exactSplitScene();
  document["volume"] = {{"generate", "blobs"}, {"size", {12, 12, 12}}};
  document["interpolation"] = "trilinear";
  document["step"] = 0.5;
  document["splats"] = {{"blend", blend}};
  document["shading"] = true;
  document["animation"] = {{"to", "histogram2d"},
                           {"degree", 3},
                           {"delay", {{"attribute", "z"}, {"value", "optimal"}}},
                           {"bins", {{"intensity", 16}, {"gradient", 16}}}};
  document["trajectories"] = {{"select", {{"sphere", {{"centre", {6, 6, 6}}, {"diameter", 5}}}}}};
  document["camera"] = {{"eye", {40, 25, 45}}, {"target", {10, 6, 6}}, {"up", {0, 1, 0}}, {"fov_deg", 45}};
  document["image"] = {{"width", 64}, {"height", 40}, {"background", {0, 0, 0, 1}}};
  return document;
}

class ReusedArrivedSplats : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ReusedArrivedSplats, GiveTheFrameOfOneDraw) {
  TestScene test = buildScene(sequenceScene(GetParam()));
  nlohmann::json fresh = sequenceScene(GetParam());
  fresh["splats"]["reuse_arrived"] = false;
  TestScene plain = buildScene(fresh);
  ASSERT_TRUE(test.scene.splats.reuseArrived);
  ASSERT_FALSE(plain.scene.splats.reuseArrived);
  render::Renderer reusing(context(), test.scene, test.volume.volume);
  render::Renderer drawing(context(), plain.scene, plain.volume.volume);
  CameraSettings moved = test.scene.camera;
  moved.eye = glm::dvec3(35, 30, 50);
  const TransferFunction narrower({{0.0, {0, 0, 0, 0}}, {0.3, {0.1, 0.3, 0.9, 0.05}}, {1, {1, 0.9, 0.5, 0.7}}});
  struct Step {
    double t;
    bool reuses;  // the frame before left arrived splats this one can take
    bool moveCamera = false;
    bool newTransfer = false;
  };
  // Arrivals grow, repeat, the camera moves, t steps back, the classification changes, all arrive.
  const std::vector<Step> steps = {{0.2, false},
                                   {0.45, true},
                                   {0.7, true},
                                   {0.7, true},
                                   {0.85, false, true},
                                   {0.9, true, true},
                                   {0.5, false, true},
                                   {0.75, false, true, true},
                                   {0.95, true, true, true},
                                   {1.0, true, true, true}};
  bool narrowed = false;
  for (const Step& step : steps) {
    const uint32_t k = uint32_t(std::llround(step.t * kSteps));
    if (step.newTransfer && !narrowed) {
      reusing.setTransferFunction(narrower);
      drawing.setTransferFunction(narrower);
      narrowed = true;
    }
    reusing.setAnimationStep(k);
    drawing.setAnimationStep(k);
    const CameraSettings& camera = step.moveCamera ? moved : test.scene.camera;
    const render::Frame a = reusing.render(camera);
    const render::Frame b = drawing.render(camera);
    SCOPED_TRACE(testing::Message() << "t = " << step.t);
    EXPECT_EQ(a.splatsDrawn, b.splatsDrawn);
    EXPECT_EQ(b.splatsReused, 0u);
    EXPECT_EQ(a.splatsReused > 0, step.reuses) << a.splatsReused;
    EXPECT_LE(a.splatsReused, a.splatsDrawn);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_EQ(maxDifference(a, b), 0.0);
    EXPECT_GT(a.linesDrawn, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Blends, ReusedArrivedSplats, ::testing::Values("unsorted", "weighted_oit"),
                         [](const auto& instance) { return std::string(instance.param); });

}  // namespace
}  // namespace voltra::test
