// Stiff and extreme cases: every test asserts a finite image, the closed form where one
// exists, agreement with the CPU reference, and convergence as the step shrinks.
// Where float32 on the GPU cannot match the double reference, the bound and its reason
// are stated next to the assertion.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

constexpr double kMaxAbs = 2.0 / 255.0;
constexpr double kRmse = 0.5 / 255.0;

void expectFinite(const render::Frame& frame, const std::string& what) {
  for (std::size_t i = 0; i < frame.rgba.size(); ++i) {
    ASSERT_TRUE(std::isfinite(frame.rgba[i])) << what << ": non-finite channel at " << i;
  }
  for (std::size_t i = 0; i < frame.rayInfo.size(); i += 4) {
    ASSERT_FALSE(std::isnan(frame.rayInfo[i])) << what << ": NaN depth at pixel " << i / 4;
  }
}

json warmTransfer() {
  return {{"points",
           {{0.0, 0.1, 0.2, 0.9, 0.0},
            {0.2, 0.1, 0.3, 1.0, 0.0},
            {0.45, 0.3, 0.8, 0.6, 0.08},
            {0.7, 1.0, 0.6, 0.2, 0.3},
            {1.0, 1.0, 1.0, 0.9, 0.9}}}};
}

class Extreme : public GpuTest {
 protected:
  // Renders on the GPU, checks finiteness and agreement with the reference; a composite
  // scene that leaves the atlas layout to "auto" also with a slot per brick (auto takes
  // the whole volume's slot for these small volumes).
  render::Frame renderAndCompare(const std::string& name, const json& document, double maxAbs = kMaxAbs,
                                 double rmse = kRmse) {
    TestScene test = buildScene(document);
    const reference::ReferenceImage expected = reference::renderReference(test.scene, test.volume.volume);
    render::Frame frame = renderChecked(name, test, expected, maxAbs, rmse);
    if (test.scene.mode == BlendMode::kComposite && !document.contains("atlas_slots")) {
      test.scene.atlasSlots = AtlasSlots::kPerBrick;
      renderChecked(name + "_per_brick", test, expected, maxAbs, rmse);
    }
    return frame;
  }

 private:
  render::Frame renderChecked(const std::string& name, const TestScene& test, const reference::ReferenceImage& expected,
                              double maxAbs, double rmse) {
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    render::Frame frame = renderer.render();
    expectFinite(frame, name);
    const std::string failure = checkImages(name, frame, expected, maxAbs, rmse);
    EXPECT_TRUE(failure.empty()) << failure;
    return frame;
  }
};

// Orthographic, down -z, one pixel per voxel column: every ray crosses the full depth.
json columnView(glm::ivec3 dims, double zLength) {
  return {{"camera",
           {{"projection", "orthographic"},
            {"eye", {dims.x / 2.0, dims.y / 2.0, zLength + 1e3}},
            {"target", {dims.x / 2.0, dims.y / 2.0, 0}},
            {"ortho_height", double(dims.y)}}},
          {"image", {{"width", dims.x}, {"height", dims.y}}}};
}

json constantMedium(glm::ivec3 dims, double alpha, double step) {
  json document = columnView(dims, dims.z);
  document["volume"] = {{"generate", "constant"}, {"size", {dims.x, dims.y, dims.z}}, {"value", 1.0}};
  document["window"] = {0.0, 1.0};
  document["step"] = step;
  document["early_termination"] = false;
  document["transfer_function"] = {{"points", {{0.0, 0.8, 0.4, 0.2, alpha}, {1.0, 0.8, 0.4, 0.2, alpha}}}};
  return document;
}

TEST_F(Extreme, OpacityAtTheLimitsOfFloat) {
  // Opacity 1 saturates within any step (extinction 1e4 per voxel has 1 - e^-1e4 = 1 in
  // double); 1 - 1e-6 and 1e-6 are where (1 - alpha)^step loses digits when computed naively.
  for (double alpha : {1.0, 1.0 - 1e-6, 0.5, 0.05, 1e-6, 0.0}) {
    for (double step : {1e-3, 0.25, 1.0, 8.0}) {
      TestScene test = buildScene(constantMedium({4, 4, 16}, alpha, step));
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      const render::Frame frame = renderer.render();
      expectFinite(frame, "alpha " + std::to_string(alpha));
      const double expected = alpha >= 1.0 ? 0.8 : 0.8 * -std::expm1(16.0 * std::log1p(-alpha));
      // Bound: compositing adds (1 - A) alpha_step to A once per sample, rounded to A's ulp
      // (2^-24 near 1). Near-constant increments round the same way every time, so the
      // error grows with the sample count N = 16 / step: N 2^-24 (1e-3 at 16000 samples),
      // plus 2e-7 for the float32 table entries.
      const double samples = 16.0 / step;
      EXPECT_NEAR(frame.rgba[0], expected, samples * 0x1p-24 + 2e-7) << "alpha " << alpha << " step " << step;
    }
  }
}

// A spike of opacity narrower than the table's spacing, between two of its entries: the
// exact evaluation renders it, and skipping (planned on the table, raised to bound the
// exact function) keeps its bricks; read through the table it is not there at all.
TEST_F(Extreme, SpikeNarrowerThanTheTable) {
  const double spacing = 1.0 / 4095.0;
  const double centre = 2000.5 * spacing;
  json document = columnView({4, 4, 8}, 8);
  document["volume"] = {{"generate", "constant"}, {"size", {4, 4, 8}}, {"value", centre}};
  document["window"] = {0.0, 1.0};
  document["early_termination"] = false;
  document["transfer_function"] = {{"points",
                                    {{centre - 0.3 * spacing, 0.8, 0.4, 0.2, 0.0},
                                     {centre, 0.8, 0.4, 0.2, 0.1},
                                     {centre + 0.3 * spacing, 0.8, 0.4, 0.2, 0.0}}}};
  const render::Frame frame = renderAndCompare("spike", document);
  // Float windowed values are 3e-8 apart near 0.49, 4e-4 of the spike's half width: the
  // peak's opacity may be that much lower.
  EXPECT_NEAR(frame.rgba[0], 0.8 * (1.0 - std::pow(0.9, 8.0)), 1e-3);
  document["transfer_evaluation"] = "table";
  TestScene test = buildScene(document);
  render::Renderer table(context(), test.scene, test.volume.volume);
  EXPECT_EQ(table.stats().bricksResident, 0u) << "the table's entries around the spike are all 0";
}

// A jump (two points at one value) takes the value above it at the jump itself, as
// TransferFunction::evaluate does: a volume exactly at the jump is the upper side's colour.
TEST_F(Extreme, JumpTakesTheValueAboveIt) {
  json document = columnView({4, 4, 8}, 8);
  document["volume"] = {{"generate", "constant"}, {"size", {4, 4, 8}}, {"value", 0.5}};
  document["window"] = {0.0, 1.0};
  document["early_termination"] = false;
  document["transfer_function"] = {
      {"points",
       {{0.0, 0.1, 0.1, 0.1, 0.0}, {0.5, 0.1, 0.1, 0.1, 0.0}, {0.5, 0.8, 0.4, 0.2, 0.1}, {1.0, 0.8, 0.4, 0.2, 0.1}}}};
  const render::Frame frame = renderAndCompare("jump", document);
  EXPECT_NEAR(frame.rgba[0], 0.8 * (1.0 - std::pow(0.9, 8.0)), 1e-5);
}

TEST_F(Extreme, TransferFunctionsAllTransparentOrAllOpaque) {
  json clear = constantMedium({8, 8, 8}, 0.0, 0.5);
  clear["volume"] = {{"generate", "marschner-lobb"}, {"size", {8, 8, 8}}};
  clear["image"]["background"] = {0.25, 0.5, 0.75, 1.0};
  TestScene test = buildScene(clear);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  EXPECT_EQ(renderer.stats().bricksResident, 0u);  // nothing to upload at all
  const render::Frame frame = renderer.render();
  for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
    ASSERT_NEAR(frame.rgba[i], 0.25, 1e-7);
    ASSERT_NEAR(frame.rgba[i + 2], 0.75, 1e-7);
  }
  json opaque = clear;
  opaque["transfer_function"] = {{"points", {{0.0, 0.3, 0.6, 0.9, 1.0}, {1.0, 0.3, 0.6, 0.9, 1.0}}}};
  opaque["early_termination"] = 0.99;
  const render::Frame solid = renderAndCompare("all_opaque", opaque);
  EXPECT_NEAR(solid.rgba[0], 0.3, 1e-7);
  EXPECT_EQ(solid.rayInfo[1], 1.0f);  // terminated at the first sample
}

TEST_F(Extreme, StepsFromAThousandthToEightVoxelsConverge) {
  json document = {{"volume", {{"generate", "marschner-lobb"}, {"size", {9, 9, 9}}}},
                   {"transfer_function", warmTransfer()},
                   {"shading", true},
                   {"early_termination", false},
                   {"camera", {{"eye", {20, 15, 25}}, {"target", {4.5, 4.5, 4.5}}}},
                   {"image", {{"width", 16}, {"height", 16}}}};
  document["step"] = 1.0 / 256.0;
  TestScene converged = buildScene(document);
  const reference::ReferenceImage truth = reference::renderReference(converged.scene, converged.volume.volume);
  double previous = std::numeric_limits<double>::infinity();
  for (double step : {8.0, 2.0, 0.5, 0.125, 1e-3}) {
    document["step"] = step;
    TestScene test = buildScene(document);
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::Frame frame = renderer.render();
    expectFinite(frame, "step " + std::to_string(step));
    const ImageError error = compareImages(frame, truth);
    // Down to step 1/8 the error must shrink with the step; at 1e-3 it must be at the
    // level of float compositing over 16000 samples (each step ~1e-7 relative).
    if (step >= 0.125) {
      EXPECT_LT(error.rmse, previous) << "step " << step;
    } else {
      EXPECT_LT(error.rmse, 1e-4) << "step " << step;
    }
    previous = error.rmse;
  }
}

TEST_F(Extreme, DegenerateVolumeShapes) {
  const std::vector<std::array<int, 3>> shapes = {{1, 1, 1}, {1, 9, 9}, {9, 1, 1}, {17, 33, 5}, {2, 2, 65}};
  for (const auto& shape : shapes) {
    const std::string name =
        "shape_" + std::to_string(shape[0]) + "x" + std::to_string(shape[1]) + "x" + std::to_string(shape[2]);
    json document = {{"volume", {{"generate", "marschner-lobb"}, {"size", {shape[0], shape[1], shape[2]}}}},
                     {"window", {0, 1}},
                     {"transfer_function", warmTransfer()},
                     {"shading", true},
                     {"brick_size", 8},
                     {"camera",
                      {{"eye", {shape[0] * 2.0 + 5, shape[1] * 1.5 + 4, shape[2] * 2.5 + 6}},
                       {"target", {shape[0] / 2.0, shape[1] / 2.0, shape[2] / 2.0}}}},
                     {"image", {{"width", 24}, {"height", 24}}}};
    renderAndCompare(name, document);
  }
}

TEST_F(Extreme, ConstantVolumeWithShadingHasNoSurface) {
  // Zero gradient everywhere: every sample is unshaded, so shading changes nothing and
  // the constant medium's closed form holds.
  json document = constantMedium({8, 8, 12}, 0.3, 0.5);
  document["shading"] = {{"ka", 0.1}, {"kd", 0.5}, {"ks", 0.9}, {"shininess", 40}};
  for (const char* gradient : {"stored", "on_the_fly"}) {
    document["gradient"] = gradient;
    const render::Frame frame = renderAndCompare(std::string("constant_shaded_") + gradient, document);
    EXPECT_NEAR(frame.rgba[0], 0.8 * (1.0 - std::pow(0.7, 12)), 2e-6) << gradient;
  }
}

TEST_F(Extreme, WindowsOfAMillionthOfTheRange) {
  // Float data spanning 1e-6 with a window as narrow: storage is normalized to the data's
  // range, so the GPU keeps the reference's precision.
  TestScene test = buildScene({{"volume", {{"generate", "marschner-lobb"}, {"size", {16, 16, 16}}}}});
  Volume narrow(test.volume.volume.dims(), VoxelType::kFloat32);
  auto from = test.volume.volume.as<float>();
  auto to = narrow.as<float>();
  for (std::size_t i = 0; i < to.size(); ++i) to[i] = 1000.0f + float(from[i]) * 1e-3f;  // range ~1e-3 around 1000
  const double lo = narrow.range().min, hi = narrow.range().max;
  const double mid = 0.5 * (lo + hi);
  Scene scene = test.scene;
  scene.transferFunction = TransferFunction(std::vector<ControlPoint>{{0.0, {0.1, 0.2, 0.9, 0.0}},
                                                                      {0.2, {0.1, 0.3, 1.0, 0.0}},
                                                                      {0.6, {1.0, 0.6, 0.2, 0.3}},
                                                                      {1.0, {1.0, 1.0, 0.9, 0.9}}});
  scene.window = glm::dvec2(mid - 0.5e-6 * (hi - lo) * 1e3, mid + 0.5e-6 * (hi - lo) * 1e3);
  scene.camera.eye = glm::dvec3(40, 30, 50);
  scene.camera.target = glm::dvec3(8, 8, 8);
  // Early termination off: a ray whose opacity ends within float rounding of the threshold
  // would stop a sample earlier or later than the reference, a 1% difference unrelated to
  // the window.
  scene.earlyTermination.reset();
  render::Renderer renderer(context(), scene, narrow);
  const render::Frame frame = renderer.render();
  expectFinite(frame, "narrow window");
  // The window is 1e-3 of the data's range here: float32 storage of the normalized value
  // carries 6e-8 of the range, i.e. 6e-5 of the window; the window is applied as
  // (s - lo) * scale, exact in the subtraction, so the windowed value keeps that 6e-5,
  // which the steepest slope of this transfer function (1.5 per window) turns into 1e-4
  // of opacity per sample, below 2/255 for the image.
  const std::string failure =
      checkImages("narrow_window", frame, reference::renderReference(scene, narrow), kMaxAbs, kRmse);
  EXPECT_TRUE(failure.empty()) << failure;
}

TEST_F(Extreme, NonFiniteVoxelsDoNotPoisonTheirNeighbours) {
  TestScene test = buildScene({{"volume", {{"generate", "sphere"}, {"size", {16, 16, 16}}}}});
  Volume poisoned(test.volume.volume.dims(), VoxelType::kFloat32);
  std::copy(test.volume.volume.as<float>().begin(), test.volume.volume.as<float>().end(), poisoned.as<float>().begin());
  Volume cleaned = poisoned;  // the same data with the defined treatment applied by hand
  const std::size_t centre = poisoned.index(8, 8, 8);
  poisoned.as<float>()[centre] = std::numeric_limits<float>::quiet_NaN();
  poisoned.as<float>()[centre + 1] = std::numeric_limits<float>::infinity();
  poisoned.as<float>()[centre + 16] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(poisoned.sanitizeNonFinite(), 3u);
  for (std::size_t i : {centre, centre + 1, centre + 16}) cleaned.as<float>()[i] = float(cleaned.range().min);
  Scene scene = test.scene;
  scene.shading.enabled = true;
  scene.transferFunction =
      TransferFunction(std::vector<ControlPoint>{{0.0, {1.0, 0.5, 0.2, 0.2}}, {1.0, {0.2, 0.5, 1.0, 0.6}}});
  scene.camera.eye = glm::dvec3(8, 8, 60);
  render::Renderer poisonedRenderer(context(), scene, poisoned);
  render::Renderer cleanedRenderer(context(), scene, cleaned);
  const render::Frame a = poisonedRenderer.render();
  const render::Frame b = cleanedRenderer.render();
  expectFinite(a, "non-finite voxels");
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST_F(Extreme, RaysAlongFacesEdgesAndThroughCorners) {
  // 9 pixels across an 8-voxel box, 9 world units wide: pixel centres at x = 0..8 exactly,
  // so the outer rays run in the faces x = 0 and x = 8, and the corner rays along edges.
  json document = {
      {"volume", {{"generate", "marschner-lobb"}, {"size", {8, 8, 8}}}},
      {"window", {0, 1}},
      {"transfer_function", warmTransfer()},
      {"shading", true},
      {"camera", {{"projection", "orthographic"}, {"eye", {4, 4, 100}}, {"target", {4, 4, 0}}, {"ortho_height", 9}}},
      {"image", {{"width", 9}, {"height", 9}}}};
  const render::Frame faces = renderAndCompare("face_rays", document);
  EXPECT_GT(faces.rgba[0] + faces.rgba[1] + faces.rgba[2], 0.0) << "the corner ray lies in the closed box";
  // A perspective ray through the corner (0, 0, 0) along the diagonal.
  document["camera"] = {
      {"projection", "perspective"}, {"eye", {-10, -10, -10}}, {"target", {0, 0, 0}}, {"fov_deg", 20}};
  renderAndCompare("corner_ray", document);
  // Axis-parallel perspective rays exactly through voxel centres and faces.
  document["camera"] = {{"projection", "perspective"}, {"eye", {4, 4, 30}}, {"target", {4, 4, 0}}, {"fov_deg", 30}};
  renderAndCompare("axis_rays", document);
  // The same rays reading a corner atlas (uint8, unshaded): cells at the faces and edges
  // load corners clamped to the volume.
  document["volume"]["type"] = "uint8";
  document["window"] = {0, 255};
  document["shading"] = false;
  document["value_atlas"] = "corners";
  renderAndCompare("axis_rays_corners", document);
  document["camera"] = {
      {"projection", "perspective"}, {"eye", {-10, -10, -10}}, {"target", {0, 0, 0}}, {"fov_deg", 20}};
  renderAndCompare("corner_ray_corners", document);
  document["camera"] = {
      {"projection", "orthographic"}, {"eye", {4, 4, 100}}, {"target", {4, 4, 0}}, {"ortho_height", 9}};
  const render::Frame cornerFaces = renderAndCompare("face_rays_corners", document);
  EXPECT_GT(cornerFaces.rgba[0] + cornerFaces.rgba[1] + cornerFaces.rgba[2], 0.0)
      << "the corner ray lies in the closed box";
}

TEST_F(Extreme, CameraOnAFaceInsideAndFarAway) {
  json base = {{"volume", {{"generate", "marschner-lobb"}, {"size", {16, 16, 16}}}},
               {"window", {0, 1}},
               {"transfer_function", warmTransfer()},
               {"shading", true},
               {"image", {{"width", 24}, {"height", 24}}}};
  json onFace = base;
  onFace["camera"] = {{"eye", {8, 8, 16}}, {"target", {8, 8, 0}}, {"fov_deg", 60}};
  renderAndCompare("eye_on_face", onFace);
  json orthoOnFace = base;
  orthoOnFace["camera"] = {
      {"projection", "orthographic"}, {"eye", {8, 8, 16}}, {"target", {8, 8, 0}}, {"ortho_height", 16}};
  renderAndCompare("ortho_eye_on_face", orthoOnFace);
  json inside = base;
  inside["camera"] = {{"eye", {5.5, 6.25, 7}}, {"target", {16, 16, 0}}, {"fov_deg", 100}};
  renderAndCompare("eye_inside", inside);
  // 10^6 box sizes away, with a field of view that still frames the volume: the ray origins
  // are moved next to the volume in double precision, so float keeps a fraction of a voxel.
  const double distance = 16e6;
  json far = base;
  far["camera"] = {{"eye", {8 + distance * 0.6, 8 + distance * 0.48, 8 + distance * 0.64}},
                   {"target", {8, 8, 8}},
                   {"fov_deg", 2.0 * std::atan(14.0 / distance) * 180.0 / 3.14159265358979}};
  const render::Frame farFrame = renderAndCompare("far_perspective", far);
  json farOrtho = far;
  farOrtho["camera"]["projection"] = "orthographic";
  farOrtho["camera"]["ortho_height"] = 28;
  renderAndCompare("far_orthographic", farOrtho);
  EXPECT_NEAR(farFrame.rayInfo[4 * (12 * 24 + 12) + 0] / distance, 1.0, 1e-5) << "depth is measured from the eye";
}

TEST_F(Extreme, TinyAndWideFieldsOfView) {
  for (double fov : {1e-3, 0.5, 120.0, 179.0}) {
    const double distance = 10.0 / std::tan(fov * 3.14159265358979 / 360.0);
    json document = {
        {"volume", {{"generate", "marschner-lobb"}, {"size", {16, 16, 16}}}},
        {"window", {0, 1}},
        {"transfer_function", warmTransfer()},
        {"camera", {{"eye", {8, 8, 8 + std::max(distance, 9.0)}}, {"target", {8, 8, 8}}, {"fov_deg", fov}}},
        {"image", {{"width", 16}, {"height", 16}}}};
    renderAndCompare("fov_" + std::to_string(fov), document);
  }
}

TEST_F(Extreme, SpacingsFromAMillionthToAMillionAndThousandToOneAspect) {
  for (const auto& spacing :
       std::vector<glm::dvec3>{{1e-6, 1e-6, 1e-6}, {1e6, 1e6, 1e6}, {1e-3, 1e-3, 1.0}, {1.0, 1000.0, 1.0}}) {
    const glm::dvec3 size(16.0, 16.0, 16.0);
    const glm::dvec3 extent = size * spacing;
    const glm::dvec3 centre = 0.5 * extent;
    const double radius = 0.5 * glm::length(extent);
    json document = {
        {"volume",
         {{"generate", "marschner-lobb"}, {"size", {16, 16, 16}}, {"spacing", {spacing.x, spacing.y, spacing.z}}}},
        {"window", {0, 1}},
        {"transfer_function", warmTransfer()},
        {"shading", true},
        {"step", 0.5},
        {"camera",
         {{"eye", {centre.x + 2.2 * radius, centre.y + 1.1 * radius, centre.z + 3.1 * radius}},
          {"target", {centre.x, centre.y, centre.z}},
          {"fov_deg", 30}}},
        {"image", {{"width", 24}, {"height", 24}}}};
    renderAndCompare("spacing_" + std::to_string(spacing.x) + "_" + std::to_string(spacing.y), document);
  }
}

TEST_F(Extreme, RaysOf4096VoxelsKeepTheirPositions) {
  // The mean of the reconstructed ramp along 4096 voxels is exactly 1/2 (see
  // AverageOfARampIsItsMean); float positions along the ray drift by ~4096 * 6e-8.
  json document = {
      {"volume", {{"generate", "ramp"}, {"size", {4096, 2, 2}}}},
      {"mode", "average"},
      {"window", {0, 1}},
      {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}}}},
      {"camera", {{"projection", "orthographic"}, {"eye", {5000, 1, 1}}, {"target", {0, 1, 1}}, {"ortho_height", 2}}},
      {"image", {{"width", 2}, {"height", 2}}}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  expectFinite(frame, "4096 voxels");
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(frame.rgba[4 * i], 0.25, 1e-5);
  // And a dense composite ray of 4096 voxels: the transmittance underflows. Opacity
  // accumulates as A (never as a shrinking transmittance), which rounds to exactly 1
  // once 1 - A < 2^-24: no denormals on the way, and the result is exactly the colour.
  json dense = constantMedium({4, 4, 4096}, 0.9, 0.5);
  dense["early_termination"] = false;
  TestScene denseTest = buildScene(dense);
  render::Renderer denseRenderer(context(), denseTest.scene, denseTest.volume.volume);
  const render::Frame denseFrame = denseRenderer.render();
  expectFinite(denseFrame, "dense 4096");
  EXPECT_FLOAT_EQ(denseFrame.rgba[0], 0.8f);
  EXPECT_EQ(denseFrame.rgba[3], 1.0f);
}

}  // namespace
}  // namespace voltra::test
