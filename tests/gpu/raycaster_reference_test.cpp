// The GPU raycaster against the CPU double-precision reference on generated volumes and
// a real dataset: every blend mode, both projections, shading, both gradient methods,
// both classification orders, jitter, nearest and trilinear, skipping on and off, bricks
// that do not divide the volume; composite scenes with both atlas layouts (a slot per
// brick, and the whole volume in one slot, which "auto" takes for these small volumes). Tolerances: max abs error 2/255
// and RMSE 0.5/255 per channel (float32 on the GPU against double on the CPU; the sampler's weights on lavapipe are
// float).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

constexpr double kMaxAbs = 2.0 / 255.0;
constexpr double kRmse = 0.5 / 255.0;

const char* kWarmTransfer =
    R"({"points": [[0.0, 0.1, 0.2, 0.9, 0.0], [0.2, 0.1, 0.3, 1.0, 0.0], [0.45, 0.3, 0.8, 0.6, 0.08],
                                            [0.7, 1.0, 0.6, 0.2, 0.3], [1.0, 1.0, 1.0, 0.9, 0.9]]})";

struct Case {
  std::string name;
  std::string json;
  bool corners = false;  // the scene must read a corner atlas (plan/scene_plan.cpp, chooseValueAtlas)
};

// Failures name the case, not the bytes of its struct.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class RaycasterReference : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(RaycasterReference, MatchesCpuReference) {
  nlohmann::json document = nlohmann::json::parse(GetParam().json);
  if (!document.contains("transfer_function")) document["transfer_function"] = nlohmann::json::parse(kWarmTransfer);
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  if (GetParam().corners) {
    ASSERT_NE(renderer.variant().cornerBits, 0) << "the case is meant for a corner atlas";
  }
  const bool composite = test.scene.mode == BlendMode::kComposite;
  if (test.scene.atlasSlots == AtlasSlots::kAuto) {
    // One slot holds any of these volumes but the one wider than maxImageDimension3D.
    const glm::ivec3 dims = test.volume.volume.dims();
    const int side = std::max({dims.x, dims.y, dims.z}) + 2;
    EXPECT_EQ(renderer.variant().wholeVolumeAtlas, composite && side <= int(context().limits().maxImageDimension3D));
  } else {
    EXPECT_EQ(renderer.variant().wholeVolumeAtlas, test.scene.atlasSlots == AtlasSlots::kWholeVolume);
  }
  const render::Frame frame = renderer.render();
  const reference::ReferenceImage expected = reference::renderReference(test.scene, test.volume.volume);
  const std::string failure = checkImages(GetParam().name, frame, expected, kMaxAbs, kRmse);
  EXPECT_TRUE(failure.empty()) << failure;
  // The scene must show something: an empty image would pass any tolerance.
  double coverage = 0.0;
  for (const auto& p : expected.rgba) coverage += p.r + p.g + p.b;
  EXPECT_GT(coverage, 0.01 * expected.rgba.size()) << "test scene renders (nearly) black";
}

const std::vector<Case> kCases = {
    {"sphere_ortho", R"({"camera": {"projection": "orthographic", "eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"sphere_perspective_shaded", R"({"camera": {"eye": [60, 40, 70], "target": [16, 16, 16], "fov_deg": 40},
                                      "shading": {"ka": 0.2, "kd": 0.7, "ks": 0.5, "shininess": 16}})"},
    {"marschner_lobb_shaded", R"({"volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                  "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5], "fov_deg": 35},
                                  "shading": {"ka": 0.3, "kd": 0.6, "ks": 0.4, "shininess": 20}})"},
    {"ramp_composite", R"({"volume": {"generate": "ramp", "size": [24, 20, 28]},
                           "camera": {"projection": "orthographic", "eye": [40, 30, 60], "target": [12, 10, 14]}})"},
    {"mip", R"({"mode": "mip", "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"minip", R"({"mode": "minip", "volume": {"generate": "marschner-lobb", "size": [33, 33, 33]},
                  "transfer_function": {"points": [[0, 1, 1, 1, 1], [1, 0.2, 0.1, 0.0, 0.5]]},
                  "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"average", R"({"mode": "average", "camera": {"eye": [10, 70, 50], "target": [16, 16, 16]},
                    "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 1, 0.8, 0.5, 1]]}})"},
    {"additive", R"({"mode": "additive", "camera": {"eye": [10, 70, 50], "target": [16, 16, 16]},
                     "window": [0, 30], "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]}})"},
    {"isosurface_shaded",
     R"({"mode": "isosurface", "iso": 0.45, "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                              "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5], "fov_deg": 35},
                              "shading": {"ka": 0.2, "kd": 0.8, "ks": 0.3, "shininess": 12}})"},
    {"preclassified_shaded", R"({"classification": "pre", "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]},
                                 "shading": true})"},
    {"preintegrated", R"({"classification": "preintegrated", "step": 1.5,
                          "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"preintegrated_shaded_jitter", R"({"classification": "preintegrated", "step": 0.7, "jitter": true, "shading": true,
                                        "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                        "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})"},
    {"preintegrated_no_skipping", R"({"classification": "preintegrated", "step": 2.0, "empty_space_skipping": false,
                                      "brick_size": 8, "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"jitter",
     R"({"jitter": true, "jitter_seed": 7, "step": 1.0, "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"nearest_shaded", R"({"interpolation": "nearest", "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]},
                           "shading": true})"},
    {"on_the_fly_gradient",
     R"({"gradient": "on_the_fly", "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}, "shading": true})"},
    {"no_skipping", R"({"empty_space_skipping": false, "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    // Many small bricks, with empty ones and occupancy boxes that end runs of samples
    // before a brick's exit: the ray loop's brick changes, skips and pre-integration chains.
    {"small_bricks_sphere_jitter", R"({"brick_size": 8, "step": 0.3, "jitter": true, "shading": true,
                                       "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"small_bricks_preintegrated", R"({"brick_size": 8, "classification": "preintegrated", "step": 0.7,
                                       "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"small_bricks_isosurface", R"({"brick_size": 8, "mode": "isosurface", "iso": 0.45,
                                    "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                    "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5], "fov_deg": 35},
                                    "shading": true})"},
    // Opacity in a band of values only: occupancy boxes tightened on both sides of it.
    {"small_bricks_band_jitter", R"({"brick_size": 8, "step": 0.4, "jitter": true,
                                     "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                     "transfer_function": {"points": [[0, 1, 0.5, 0.2, 0], [0.4, 1, 0.5, 0.2, 0],
                                                                      [0.5, 1, 0.9, 0.6, 0.4], [0.6, 0.3, 0.5, 1, 0],
                                                                      [1, 0.3, 0.5, 1, 0]]},
                                     "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})"},
    {"small_bricks_mip",
     R"({"brick_size": 8, "mode": "mip", "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"small_bricks_odd_dims", R"({"brick_size": 8, "volume": {"generate": "marschner-lobb", "size": [37, 29, 23]},
                                  "camera": {"eye": [70, 50, 60], "target": [18.5, 14.5, 11.5]}, "shading": true})"},
    {"anisotropic_spacing", R"({"volume": {"generate": "sphere", "size": [32, 32, 16], "spacing": [1, 1, 2.5]},
                                "camera": {"eye": [60, 60, 80], "target": [16, 16, 20]}, "shading": true})"},
    {"directional_light_gradient_opacity", R"({"light": {"type": "directional", "direction": [1, 1, 0.2]},
                                              "gradient_opacity": 8.0, "shading": true,
                                              "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                              "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})"},
    {"camera_inside", R"({"camera": {"eye": [16, 16, 16], "target": [16, 16, 0], "fov_deg": 80}, "shading": true})"},
    // A side above maxImageDimension3D (4096 on lavapipe): the atlas packs bricks in a
    // cube, so slots sit far from their volume positions; the view crosses brick faces.
    {"wider_than_max_image_dimension", R"({"volume": {"generate": "marschner-lobb", "size": [4200, 8, 8]},
                                           "window": [0, 1], "shading": true,
                                           "camera": {"eye": [2160, 30, 40], "target": [2112, 4, 4], "fov_deg": 40}})"},
    // uint8: an R8 atlas, filtered in float like R16 (clamp-to-border addressing), or a
    // corner atlas (one fetch per trilinear sample, interpolated in the shader): every
    // mode, bricks that do not divide the volume, a camera inside it.
    {"uint8_dataset_like", R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                               "value_atlas": "voxels", "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})"},
    {"uint8_corners", R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                          "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_small_bricks_odd_dims_jitter",
     R"({"volume": {"generate": "blobs", "size": [37, 29, 23], "type": "uint8"},
                                                       "brick_size": 8, "step": 0.3, "jitter": true,
                                                       "camera": {"eye": [70, 50, 60], "target": [18.5, 14.5, 11.5]}})",
     true},
    {"uint8_corners_ortho_no_skipping", R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                            "empty_space_skipping": false, "transfer_evaluation": "table",
                                            "camera": {"projection": "orthographic", "eye": [20, 20, 90],
                                                       "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_camera_inside", R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                        "camera": {"eye": [20, 22, 18], "target": [20, 22, 0], "fov_deg": 80}})",
     true},
    {"uint8_corners_mip", R"({"mode": "mip", "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                              "brick_size": 8, "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_minip", R"({"mode": "minip", "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                "transfer_function": {"points": [[0, 1, 1, 1, 1], [1, 0.2, 0.1, 0.0, 0.5]]},
                                "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_average",
     R"({"mode": "average", "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                  "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 1, 0.8, 0.5, 1]]},
                                  "camera": {"eye": [10, 90, 60], "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_additive",
     R"({"mode": "additive", "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                   "window": [0, 60], "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]},
                                   "camera": {"eye": [10, 90, 60], "target": [20, 20, 20]}})",
     true},
    {"uint8_corners_isosurface", R"({"mode": "isosurface", "iso": 0.35, "brick_size": 8, "shading": false,
                                     "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                     "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    // Gradients on the fly from six more corner loads per sample (apron 2).
    {"uint8_corners_on_the_fly_shaded", R"({"volume": {"generate": "blobs", "size": [37, 29, 23], "type": "uint8"},
                                            "gradient": "on_the_fly", "shading": true, "brick_size": 8,
                                            "camera": {"eye": [70, 50, 60], "target": [18.5, 14.5, 11.5]}})",
     true},
    {"uint8_corners_on_the_fly_gradient_opacity",
     R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                                      "gradient": "on_the_fly", "gradient_opacity": 8.0, "shading": true,
                                                      "light": {"type": "directional", "direction": [1, 1, 0.2]},
                                                      "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    {"int16_corners_on_the_fly_isosurface",
     R"({"mode": "isosurface", "iso": 0.45, "gradient": "on_the_fly", "shading": true,
                                                "volume": {"generate": "marschner-lobb", "size": [41, 41, 41], "type": "int16"},
                                                "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5], "fov_deg": 35}})",
     true},
    {"uint8_corners_preintegrated", R"({"classification": "preintegrated", "step": 0.7, "jitter": true,
                                        "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint8"},
                                        "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
    // Composite post-classification evaluates the transfer function exactly at
    // power-of-two steps (volume/transfer_ramps.hpp): a jump, a quarter and a double step
    // (both branches of the step opacity), and the table at the default step.
    {"exact_jump_quarter_step", R"({"step": 0.25, "shading": true,
                                    "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                    "transfer_function": {"points": [[0.3, 1, 0.5, 0.2, 0], [0.45, 1, 0.5, 0.2, 0.1],
                                                                     [0.45, 0.3, 0.9, 0.6, 0.6], [0.7, 0.3, 0.5, 1, 0.2]]},
                                    "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})"},
    {"exact_double_step", R"({"step": 2.0, "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    // A shininess that is not an integer takes pow(); the others are powers by squaring.
    {"shininess_not_integer", R"({"shading": {"ka": 0.2, "kd": 0.6, "ks": 0.6, "shininess": 6.5},
                                  "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
                                  "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})"},
    {"table_shaded", R"({"transfer_evaluation": "table", "shading": true,
                         "camera": {"eye": [60, 40, 70], "target": [16, 16, 16]}})"},
    {"uint16_dataset_like", R"({"volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint16"},
                                "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}, "shading": true})"},
    // 16-bit corner atlases (RGBA32UI texels) of uint16 and int16 volumes.
    {"uint16_corners_small_bricks_odd_dims",
     R"({"volume": {"generate": "blobs", "size": [37, 29, 23], "type": "uint16"},
                                                 "brick_size": 8, "step": 0.3, "jitter": true,
                                                 "camera": {"eye": [70, 50, 60], "target": [18.5, 14.5, 11.5]}})",
     true},
    {"int16_corners_mip",
     R"({"mode": "mip", "volume": {"generate": "marschner-lobb", "size": [41, 41, 41], "type": "int16"},
                              "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5]}})",
     true},
    {"int16_corners_isosurface", R"({"mode": "isosurface", "iso": 0.45, "brick_size": 8, "shading": false,
                                     "volume": {"generate": "marschner-lobb", "size": [41, 41, 41], "type": "int16"},
                                     "camera": {"eye": [80, 60, 90], "target": [20.5, 20.5, 20.5], "fov_deg": 35}})",
     true},
    {"uint16_corners_preintegrated", R"({"classification": "preintegrated", "step": 0.7,
                                         "volume": {"generate": "blobs", "size": [40, 40, 40], "type": "uint16"},
                                         "camera": {"eye": [90, 70, 100], "target": [20, 20, 20]}})",
     true},
};

INSTANTIATE_TEST_SUITE_P(Scenes, RaycasterReference, ::testing::ValuesIn(kCases),
                         [](const auto& param) { return param.param.name; });

// The composite cases again with a slot per brick: rays walk brick by brick.
std::vector<Case> perBrickCases() {
  std::vector<Case> cases;
  for (const Case& c : kCases) {
    nlohmann::json document = nlohmann::json::parse(c.json);
    if (document.value("mode", "composite") != "composite") continue;
    document["atlas_slots"] = "per_brick";
    cases.push_back({c.name, document.dump(), c.corners});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(PerBrick, RaycasterReference, ::testing::ValuesIn(perBrickCases()),
                         [](const auto& param) { return param.param.name; });

TEST_F(GpuTest, NucleonDatasetMatchesReference) {
  nlohmann::json document = {
      {"volume", {{"file", sharedDataPath("nucleon/nucleon.raw")}, {"dims", {41, 41, 41}}, {"type", "uint8"}}},
      {"window", {0, 255}},
      {"transfer_function", nlohmann::json::parse(kWarmTransfer)},
      {"camera", {{"eye", {90, 70, 100}}, {"target", {20.5, 20.5, 20.5}}}},
      {"shading", true}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const std::string failure = checkImages("nucleon", renderer.render(),
                                          reference::renderReference(test.scene, test.volume.volume), kMaxAbs, kRmse);
  EXPECT_TRUE(failure.empty()) << failure;
}

// An R8 atlas holds v / 255, an R16 atlas of the same volume times 257 the same values:
// filtered in float, as the volume sampler's clamp-to-border keeps lavapipe doing, the two
// images agree to float rounding. Lavapipe's 8-bit filter (clamp-to-edge) is ~1e-3 off.
// A corner atlas (trilinear only) interpolates the same codes in the shader: the same again,
// for 8-bit corners against the R16 atlas and for 16-bit corners of the uint16 volume.
TEST_F(GpuTest, EightBitAtlasFiltersLikeSixteenBit) {
  struct Variant {
    const char* interpolation;
    const char* atlas;
    AtlasEncoding encoding;
  };
  for (const Variant& variant : {Variant{"trilinear", "voxels", AtlasEncoding::kValue8},
                                 Variant{"trilinear", "corners", AtlasEncoding::kCorners8},
                                 Variant{"nearest", "auto", AtlasEncoding::kValue8}}) {
    nlohmann::json document = {{"volume", {{"generate", "blobs"}, {"size", {40, 40, 40}}, {"type", "uint8"}}},
                               {"window", {0, 255}},
                               {"transfer_function", nlohmann::json::parse(kWarmTransfer)},
                               {"interpolation", variant.interpolation},
                               {"value_atlas", variant.atlas},
                               {"camera", {{"eye", {90, 70, 100}}, {"target", {20, 20, 20}}}}};
    TestScene narrow = buildScene(document);
    const Volume& bytes = narrow.volume.volume;
    Volume wide(bytes.dims(), VoxelType::kUint16);
    for (std::size_t i = 0; i < bytes.voxelCount(); ++i)
      wide.as<uint16_t>()[i] = uint16_t(bytes.as<uint8_t>()[i] * 257u);
    Scene wideScene = narrow.scene;
    wideScene.window = glm::dvec2(0.0, 65535.0);
    wideScene.valueAtlas = ValueAtlas::kVoxels;
    render::Renderer r8(context(), narrow.scene, bytes);
    render::Renderer r16(context(), wideScene, wide);
    const std::string name = std::string(variant.interpolation) + ", " + variant.atlas;
    ASSERT_EQ(r8.plan().encodings, std::vector<AtlasEncoding>{variant.encoding}) << name;
    ASSERT_EQ(r16.plan().encodings, std::vector<AtlasEncoding>{AtlasEncoding::kValue16}) << name;
    const render::Frame a = r8.render(), b = r16.render();
    double largest = 0.0, coverage = 0.0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
      largest = std::max(largest, double(std::abs(a.rgba[i] - b.rgba[i])));
      coverage += b.rgba[i];
    }
    EXPECT_LT(largest, 1e-5) << name;
    EXPECT_GT(coverage, 0.1 * a.rgba.size()) << name;
    if (std::string(variant.atlas) == "corners") {
      Scene wideCorners = wideScene;
      wideCorners.valueAtlas = ValueAtlas::kCorners;
      render::Renderer c16(context(), wideCorners, wide);
      ASSERT_EQ(c16.plan().encodings, std::vector<AtlasEncoding>{AtlasEncoding::kCorners16});
      const render::Frame c = c16.render();
      double largest16 = 0.0;
      for (std::size_t i = 0; i < c.rgba.size(); ++i)
        largest16 = std::max(largest16, double(std::abs(c.rgba[i] - b.rgba[i])));
      EXPECT_LT(largest16, 1e-5) << "16-bit corners";
    }
  }
}

}  // namespace
}  // namespace voltra::test
