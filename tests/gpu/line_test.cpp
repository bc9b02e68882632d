// Illuminated lines on the device: an axis-aligned segment covers its row and nothing above
// or below, in the colour the CPU's corrected Zoeckler terms give (reference/line_lighting.hpp);
// a line parallel to the light keeps the ambient term only; zero-length segments are left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "reference/line_lighting.hpp"
#include "reference/sampling.hpp"
#include "reference/shading.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

// A transparent volume, an orthographic view down -z at 2 pixels per world unit, and one
// polyline at world y 7.875 (framebuffer row 16, a quarter pixel below its top edge).
nlohmann::json lineScene(const nlohmann::json& points) {
  return {{"volume", {{"generate", "sphere"}, {"size", {16, 16, 16}}}},
          {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}}}},
          {"lines", {{"polylines", {{{"points", points}, {"color", {0.2, 0.4, 0.6, 1.0}}}}}}},
          {"camera",
           {{"projection", "orthographic"},
            {"eye", {8, 8, 40}},
            {"target", {8, 8, 8}},
            {"up", {0, 1, 0}},
            {"ortho_height", 16}}},
          {"image", {{"width", 32}, {"height", 32}, {"background", {0, 0, 0, 1}}}}};
}

glm::dvec3 pixel(const render::Frame& frame, int x, int y) {
  const std::size_t i = (std::size_t(y) * frame.width + x) * 4;
  return {frame.rgba[i], frame.rgba[i + 1], frame.rgba[i + 2]};
}

TEST_F(GpuTest, AxisAlignedLineCoversItsRowInTheLitColour) {
  TestScene test = buildScene(lineScene({{3.1, 7.875, 10}, {12.9, 7.875, 10}}));
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  EXPECT_EQ(frame.linesDrawn, 1u);
  EXPECT_GT(frame.passMs("lines"), 0.0);
  // Headlight along +z, tangent +x: L.T = V.T = 0, so the terms are (ka + kd, ks).
  const glm::dvec3 view(0, 0, 1);
  const glm::dvec2 terms = reference::lineLightingTerms({1, 0, 0}, view, view, test.scene.shading, 1.0);
  const glm::dvec3 expected = reference::shadeColor({0.2, 0.4, 0.6}, terms);
  for (int x = 8; x <= 23; ++x) {
    const glm::dvec3 on = pixel(frame, x, 16);
    EXPECT_NEAR(on.r, expected.r, 1e-5) << "x " << x;
    EXPECT_NEAR(on.g, expected.g, 1e-5) << "x " << x;
    EXPECT_NEAR(on.b, expected.b, 1e-5) << "x " << x;
    for (int y : {14, 15, 17, 18}) EXPECT_EQ(pixel(frame, x, y), glm::dvec3(0.0)) << "x " << x << " y " << y;
  }
  for (int y = 0; y < 32; ++y) EXPECT_EQ(pixel(frame, 2, y), glm::dvec3(0.0)) << "left of the line, y " << y;
}

TEST_F(GpuTest, LineParallelToTheLightKeepsTheAmbientTermAndZeroSegmentsAreLeftOut) {
  // Along y, lit by a directional light along y: L.T = 1, so no diffuse and no specular.
  nlohmann::json document = lineScene({{8.125, 2, 10}, {8.125, 2, 10}, {8.125, 14, 10}, {8.125, 14, 10}});
  document["light"] = {{"type", "directional"}, {"direction", {0, 1, 0}}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  EXPECT_EQ(frame.linesDrawn, 1u) << "two of the three segments have no length";
  const glm::dvec3 expected = glm::dvec3(0.2, 0.4, 0.6) * test.scene.shading.ka;
  for (int y = 8; y <= 23; ++y) {
    const glm::dvec3 on = pixel(frame, 16, y);
    EXPECT_NEAR(on.r, expected.r, 1e-5) << "y " << y;
    EXPECT_NEAR(on.b, expected.b, 1e-5) << "y " << y;
  }
  for (float v : frame.rgba) ASSERT_TRUE(std::isfinite(v));
}

// The transfer function's colour at the volume's value at world point p, computed as the
// reference raycaster classifies a sample (the renderer's twin: plan/line_colors.cpp).
glm::dvec3 colorAtPoint(const TestScene& test, const TransferFunction& function, glm::dvec3 p) {
  const Volume& volume = test.volume.volume;
  const reference::VolumeSampler sampler(volume, Interpolation::kTrilinear, GradientMethod::kStored);
  const glm::dvec3 index = glm::inverse(volume.indexToWorld()) * (p - volume.origin);
  const double raw = volume.storageOffset() + sampler.value(index) * volume.storageScale();
  const glm::dvec2 window = *test.scene.window;
  return glm::dvec3(function.evaluate(std::clamp((raw - window.x) / (window.y - window.x), 0.0, 1.0)));
}

TEST_F(GpuTest, LinesFromACsvFileColouredByValueFollowTheTransferFunction) {
  // A polyline along x through a ramp, read from a CSV file, unlit, at half opacity: every
  // pixel of a segment's interior shows its ends' transfer-function colours interpolated.
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "voltra_lines_by_value.csv";
  const std::vector<double> xs = {3.1, 6.0, 9.7, 12.9};
  {
    std::ofstream out(file);
    out << "line_id,x,y,z\n";
    for (double x : xs) out << "1," << x << ",7.875,10\n";
  }
  nlohmann::json document = lineScene({});
  document["volume"] = {{"generate", "ramp"}, {"size", {16, 16, 16}}};
  document["window"] = {0, 1};
  document["transfer_function"] = {{"points", {{0, 1, 0, 0, 0}, {0.5, 0, 1, 0, 0}, {1, 0, 0.5, 1, 0}}}};
  document["lines"] = {{"file", file.string()}, {"color", "by_value"}, {"opacity", 0.5}, {"lit", false}};
  TestScene test = buildScene(document);
  std::filesystem::remove(file);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const TransferFunction reversed({{0.0, {0, 0.5, 1, 0}}, {0.5, {0, 1, 0, 0}}, {1.0, {1, 0, 0, 0}}});
  const TransferFunction original = test.scene.transferFunction;
  for (const TransferFunction* function : {&original, &reversed}) {
    if (function == &reversed) renderer.setTransferFunction(reversed);
    const render::Frame frame = renderer.render();
    EXPECT_EQ(frame.linesDrawn, 3u);
    int checked = 0;
    for (int x = 0; x < 32; ++x) {
      const double world = (x + 0.5) / 2.0;  // 2 pixels per world unit, the image centred on x = 8
      for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        // Pixels within a pixel of a joint may be covered by both segments there.
        if (world < xs[k] + 0.5 || world > xs[k + 1] - 0.5) continue;
        const double s = (world - xs[k]) / (xs[k + 1] - xs[k]);
        const glm::dvec3 expected = 0.5 * glm::mix(colorAtPoint(test, *function, {xs[k], 7.875, 10}),
                                                   colorAtPoint(test, *function, {xs[k + 1], 7.875, 10}), s);
        const glm::dvec3 on = pixel(frame, x, 16);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(on[c], expected[c], 1e-4) << "x " << x << " channel " << c;
        ++checked;
      }
    }
    EXPECT_GE(checked, 14);
  }
}

}  // namespace
}  // namespace voltra::test
