// The splat pass against its CPU reference (reference/splat_reference.hpp): render_mode
// "splats" and "hybrid" (the layer inserted into the cropped raycast), both projections,
// Gaussian and flat footprints, the three blends, shading, the camera inside the volume, a
// splat budget's subset; within the raycaster's tolerances. And the splats drawn equal the
// voxels the scene shows.
#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "support/geometry_reference.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

constexpr double kMaxAbs = 2.0 / 255.0;
constexpr double kRmse = 0.5 / 255.0;

struct SplatCase {
  std::string name;
  std::string json;
};
void PrintTo(const SplatCase& c, std::ostream* out) { *out << c.name; }

const char* kTransfer = R"({"points": [[0, 0, 0, 0, 0], [0.3, 0.1, 0.3, 0.9, 0], [0.5, 0.2, 0.8, 0.5, 0.25],
                                       [0.8, 1.0, 0.6, 0.2, 0.5], [1, 1, 1, 0.9, 0.7]]})";

class SplatReference : public GpuTest, public ::testing::WithParamInterface<SplatCase> {};

TEST_P(SplatReference, MatchesCpuReference) {
  nlohmann::json document = nlohmann::json::parse(GetParam().json);
  document["transfer_function"] = nlohmann::json::parse(kTransfer);
  if (!document.contains("volume")) document["volume"] = {{"generate", "sphere"}, {"size", {12, 12, 12}}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  const reference::PointRules rules = devicePointRules(context());
  // The scene keeps clear of decisions float and double may take differently (a size at a
  // rounding boundary, a flat square's edge at a pixel centre).
  const auto splats = reference::referenceSplats(test.scene, test.volume.volume, test.scene.camera, rules);
  ASSERT_GT(reference::rasterizationClearance(test.scene, splats, rules), 1.0 / 256.0) << "choose another camera";
  const reference::ReferenceImage expected = geometryReference(test.scene, test.volume.volume, rules);
  const std::string failure = checkImages(GetParam().name, frame, expected, kMaxAbs, kRmse);
  EXPECT_TRUE(failure.empty()) << failure;
  // Every voxel of the splat region the transfer function shows is drawn (the device clips);
  // under a budget, the subset's (every case of one sees the whole volume: the reference's).
  const std::size_t splatted = splattedVoxelCount(test.scene, test.volume.volume);
  if (const auto budget = test.scene.splats.budget) {
    ASSERT_GT(splatted, std::size_t(*budget)) << "the case must exceed its budget";
    EXPECT_EQ(frame.splatsDrawn, splats.size());
    EXPECT_NEAR(double(splats.size()), double(*budget), 0.25 * *budget);
  } else {
    EXPECT_EQ(frame.splatsDrawn, splatted);
  }
  EXPECT_GT(splats.size(), 10u) << "the case must draw splats in view";
  EXPECT_GT(frame.passMs("splats"), 0.0);
}

const std::vector<SplatCase> kCases = {
    {"gaussian_ortho", R"({"render_mode": "splats",
        "camera": {"projection": "orthographic", "eye": [40, 30, 50], "target": [6, 6, 6]}})"},
    {"gaussian_perspective_shaded", R"({"render_mode": "splats", "shading": {"ks": 0.5, "shininess": 12},
        "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})"},
    {"flat_axis_view_sorted", R"({"render_mode": "splats", "splats": {"kernel": "flat", "blend": "sorted"},
        "camera": {"projection": "orthographic", "eye": [6, 6, -40], "target": [6, 6, 6], "up": [0, 1, 0],
                   "ortho_height": 32}})"},
    {"gaussian_sorted_large", R"({"render_mode": "splats", "splats": {"blend": "sorted", "size": 1.6},
        "camera": {"projection": "orthographic", "eye": [-30, 20, 35], "target": [6, 6, 6]}})"},
    {"weighted_oit", R"({"render_mode": "splats", "splats": {"blend": "weighted_oit"},
        "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})"},
    {"camera_inside", R"({"render_mode": "splats",
        "camera": {"eye": [6, 6, 7.5], "target": [6, 6, 0], "fov_deg": 90}})"},
    {"hybrid_in_ray_shaded", R"({"render_mode": "hybrid", "hybrid": {"axis": "x", "index": 6}, "shading": true,
        "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})"},
    {"hybrid_behind_the_raycast", R"({"render_mode": "hybrid", "hybrid": {"axis": "z", "index": 5},
        "camera": {"projection": "orthographic", "eye": [8, 5, 40], "target": [6, 6, 6]}})"},
    {"hybrid_in_front_of_the_raycast_sorted", R"({"render_mode": "hybrid", "hybrid": {"axis": "z", "index": 7},
        "splats": {"blend": "sorted"}, "camera": {"eye": [4, 7, -30], "target": [6, 6, 6], "fov_deg": 30}})"},
    {"hybrid_oit_mip_like_window", R"({"render_mode": "hybrid", "hybrid": {"axis": "y", "index": 4},
        "splats": {"blend": "weighted_oit"}, "window": [0.1, 0.9],
        "camera": {"eye": [30, 35, 20], "target": [6, 6, 6], "fov_deg": 35}})"},
    {"budget_gaussian_shaded", R"({"render_mode": "splats", "splats": {"budget": 150}, "shading": true,
        "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})"},
    {"budget_sorted", R"({"render_mode": "splats", "splats": {"blend": "sorted", "budget": 100, "size": 1.6},
        "camera": {"projection": "orthographic", "eye": [-30, 20, 35], "target": [6, 6, 6]}})"},
    {"budget_hybrid_in_ray", R"({"render_mode": "hybrid", "hybrid": {"axis": "x", "index": 7},
        "splats": {"budget": 60}, "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})"},
};

INSTANTIATE_TEST_SUITE_P(Scenes, SplatReference, ::testing::ValuesIn(kCases),
                         [](const auto& instance) { return instance.param.name; });

}  // namespace
}  // namespace voltra::test

namespace voltra::test {
namespace {

// A new transfer function re-selects and re-classifies the splats: the next frame is the
// reference's of the edited scene.
TEST_F(GpuTest, SplatsFollowANewTransferFunction) {
  nlohmann::json document = nlohmann::json::parse(R"({"render_mode": "hybrid", "hybrid": {"axis": "y", "index": 6},
      "volume": {"generate": "sphere", "size": [12, 12, 12]},
      "camera": {"eye": [30, 25, 40], "target": [6, 6, 6], "fov_deg": 35}})");
  document["transfer_function"] = nlohmann::json::parse(kTransfer);
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const std::size_t before = renderer.render().splatsDrawn;
  const TransferFunction narrower(
      {{0.0, {0, 0, 0, 0}}, {0.6, {0, 0, 0, 0}}, {0.8, {1, 0.5, 0.2, 0.6}}, {1, {1, 1, 1, 0.9}}});
  renderer.setTransferFunction(narrower);
  const render::Frame frame = renderer.render();
  test.scene.transferFunction = narrower;
  EXPECT_EQ(frame.splatsDrawn, splattedVoxelCount(test.scene, test.volume.volume));
  EXPECT_LT(frame.splatsDrawn, before);
  const std::string failure =
      checkImages("splats_new_transfer_function", frame,
                  geometryReference(test.scene, test.volume.volume, devicePointRules(context())), kMaxAbs, kRmse);
  EXPECT_TRUE(failure.empty()) << failure;
}

}  // namespace
}  // namespace voltra::test
