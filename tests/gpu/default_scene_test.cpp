// The picture a scene gets from its defaults, on volumes made here and named as files (so
// that the rules for data from files apply): each image is held to the CPU reference and
// to a property computed here from the volume or the pixels, not from the renderer.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "scene/label_transfer.hpp"
#include "scene/presets.hpp"
#include "scene/scene_json.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/made_volumes.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

constexpr double kMaxAbs = 2.0 / 255.0;
constexpr double kRmse = 0.5 / 255.0;

class DefaultScene : public GpuTest {
 protected:
  // The scene of a volume file with `keys`, its defaults resolved from `volume`, rendered
  // and held to the reference.
  render::Frame render(const std::string& name, const json& keys, const Volume& volume, Scene* resolved = nullptr) {
    json document = {{"volume", {{"file", name + ".nii.gz"}}}, {"image", {{"width", 96}, {"height", 96}}}};
    document.merge_patch(keys);
    Scene scene = parseScene(document, "/");
    resolveDefaults(scene, volume);
    render::Renderer renderer(context(), scene, volume);
    render::Frame frame = renderer.render();
    const std::string failure = checkImages(name, frame, reference::renderReference(scene, volume), kMaxAbs, kRmse);
    EXPECT_TRUE(failure.empty()) << failure;
    if (resolved) *resolved = scene;
    return frame;
  }
};

glm::dvec3 pixel(const render::Frame& frame, int x, int y) {
  const float* p = &frame.rgba[(std::size_t(y) * frame.width + x) * 4];
  return {p[0], p[1], p[2]};
}

// Pixels that show the volume over the black background.
bool shows(glm::dvec3 rgb) { return std::max({rgb.r, rgb.g, rgb.b}) > 0.5 / 255.0; }

TEST_F(DefaultScene, MipOfALongBrightTailSaturatesUnderOnePercent) {
  const Volume volume = madeBrightTail({64, 64, 64});
  Scene scene;
  const render::Frame frame = render("tail_mip", {{"mode", "mip"}}, volume, &scene);
  int object = 0, saturated = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const glm::dvec3 rgb = pixel(frame, x, y);
      object += shows(rgb) ? 1 : 0;
      saturated += rgb.r >= 254.5 / 255.0 ? 1 : 0;
    }
  EXPECT_GT(object, 1000) << "the ball shows";
  EXPECT_LT(saturated, 0.01 * object) << saturated << " of " << object << " pixels white";
  RecordProperty("saturated_fraction", std::to_string(double(saturated) / double(object)));
  // The composite window on the same data would make much of the ball white.
  Scene composite;
  render("tail_composite_window", json::object(), volume, &composite);
  const render::Frame silhouette = render(
      "tail_mip_composite_window", {{"mode", "mip"}, {"window", {composite.window->x, composite.window->y}}}, volume);
  int white = 0;
  for (std::size_t i = 0; i < silhouette.rgba.size(); i += 4) white += silhouette.rgba[i] >= 254.5 / 255.0 ? 1 : 0;
  EXPECT_GT(white, object / 10);
  RecordProperty("composite_window_saturated_fraction", std::to_string(double(white) / double(object)));
}

TEST_F(DefaultScene, IsosurfaceIsShadedOnTheObjectsBoundary) {
  // The ball of madeBrightTail (radius 14.4 voxels), seen orthographically with one pixel per
  // voxel: the middle of its window lies in the bright tail, inside the ball.
  const Volume volume = madeBrightTail({48, 48, 48});
  const json keys = {{"mode", "isosurface"},
                     {"image", {{"width", 48}, {"height", 48}}},
                     {"camera", {{"projection", "orthographic"}, {"ortho_height", 48}}}};
  const render::Frame frame = render("iso_ball", keys, volume);
  int hits = 0;
  double darkest = 1.0, brightest = 0.0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const glm::dvec3 rgb = pixel(frame, x, y);
      if (!shows(rgb)) continue;
      ++hits;
      darkest = std::min(darkest, rgb.g);
      brightest = std::max(brightest, rgb.g);
    }
  // The surface is the ball's: its silhouette is the ball's disc (pi 14.4^2 = 651 pixels),
  // not the scattered bright voxels that half the window would find.
  EXPECT_NEAR(hits, 651, 40);
  // Shaded: the rim, seen edge-on, is darker than the centre, which faces the light.
  EXPECT_GT(brightest - darkest, 0.4);
  EXPECT_NEAR(pixel(frame, 24, 24).g, brightest, 0.1);
}

TEST_F(DefaultScene, FileOnlySceneFillsTheFrameWithTheObject) {
  // A ball of radius 0.23 of the box (5% of its volume), off-centre, in exact zeros (a
  // skull-stripped scan, a simulation's vacuum).
  const Volume volume = madeBall({80, 80, 80}, VoxelType::kUint8, {28, 50, 36}, 18.4, 0.0, 200.0, 20.0, 0.0);
  const render::Frame frame = render("small_object", json::object(), volume);
  glm::ivec2 lo(frame.width), hi(-1);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      if (!shows(pixel(frame, x, y))) continue;
      lo = glm::min(lo, glm::ivec2(x, y));
      hi = glm::max(hi, glm::ivec2(x, y));
    }
  const glm::ivec2 extent = hi - lo + 1;
  RecordProperty("coverage",
                 std::to_string(double(std::max(extent.x, extent.y)) / std::min(frame.width, frame.height)));
  EXPECT_GE(std::max(extent.x, extent.y), 0.75 * std::min(frame.width, frame.height))
      << "the object spans " << extent.x << " x " << extent.y << " pixels";
  EXPECT_GT(lo.x, 0);
  EXPECT_LT(hi.y, frame.height - 1) << "and stays inside the frame";
}

// Labels 1, 2 and 3 (madeLabels) seen orthographically down -z, the pixel centres between
// voxel centres (64 pixels over 40 voxels), unshaded: every pixel is the background or
// exactly the colour of the first label its voxel column meets (labels are opaque), with
// no other colour where labels meet, as nearest reconstruction and steps halfway between
// labels give; trilinear samples at the 1|3 border take the value 2, label 2's colour.
TEST_F(DefaultScene, LabelMapShowsExactlyItsColours) {
  const glm::ivec3 dims(40, 40, 40);
  const Volume volume = madeLabels(dims, VoxelType::kUint8);
  const json keys = {
      {"shading", false},
      {"image", {{"width", 64}, {"height", 64}}},
      {"camera",
       {{"projection", "orthographic"}, {"eye", {20, 20, 1000}}, {"target", {20, 20, 20}}, {"ortho_height", 40}}}};
  Scene scene;
  const render::Frame frame = render("labels", keys, volume, &scene);
  EXPECT_EQ(scene.interpolation, Interpolation::kNearest);
  std::set<int> seen;
  for (int row = 0; row < 64; ++row)
    for (int column = 0; column < 64; ++column) {
      const glm::dvec2 world(20.0 + ((column + 0.5) / 64.0 - 0.5) * 40.0, 20.0 + (0.5 - (row + 0.5) / 64.0) * 40.0);
      int label = 0;
      for (int z = dims.z - 1; z >= 0 && label == 0; --z) {
        label = madeLabelAt(glm::dvec3(glm::floor(world) + 0.5, z + 0.5), dims);
      }
      const glm::dvec3 expected = label == 0 ? glm::dvec3(0.0) : labelColour(label - 1);
      const glm::dvec3 actual = pixel(frame, column, row);
      ASSERT_LT(glm::length(actual - expected), 1e-5)
          << "pixel (" << column << ", " << row << ") of label " << label << ": (" << actual.r << ", " << actual.g
          << ", " << actual.b << ")";
      seen.insert(label);
    }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3}));
}

// Whether `rgb` is label colour `c` under Blinn-Phong shading, min(c a + s, 1) with a, s >= 0
// (diffuse scales the colour, specular adds white): a least-squares fit of a and s on the
// channels below 1, whose residual is float rounding for the label's own colour and far
// larger for a blend of two labels' (no label colour lies in the plane of another and white).
// Two free channels fit any colour exactly: only `checked` (all three below 1) pixels tell.
bool isShadedColour(glm::dvec3 rgb, glm::dvec3 c, bool& checked) {
  constexpr double kTolerance = 1e-5;
  std::vector<int> free;
  for (int k = 0; k < 3; ++k) {
    if (rgb[k] < 1.0 - kTolerance) free.push_back(k);
  }
  checked = free.size() == 3;
  if (free.size() < 2) return false;
  // Normal equations of [c_k 1] (a, s) = rgb_k over the free channels.
  double scc = 0, sc = 0, n = double(free.size()), scp = 0, sp = 0;
  for (const int k : free) {
    scc += c[k] * c[k];
    sc += c[k];
    scp += c[k] * rgb[k];
    sp += rgb[k];
  }
  const double det = scc * n - sc * sc;
  if (std::abs(det) < 1e-12) return false;
  const double a = (scp * n - sc * sp) / det, s = (scc * sp - sc * scp) / det;
  if (a <= 0.0 || s < -kTolerance) return false;
  for (int k = 0; k < 3; ++k) {
    const double fitted = std::min(c[k] * a + s, 1.0);
    if (std::abs(fitted - rgb[k]) > kTolerance) return false;
  }
  return true;
}

// The default scene of the same labels (a file-only scene: perspective, shaded): every pixel
// that shows something is a label's colour under its lighting, exactly one label's where no
// channel saturates, and each label shows in such pixels.
TEST_F(DefaultScene, ShadedLabelMapShowsOnlyItsColours) {
  const Volume volume = madeLabels({40, 40, 40}, VoxelType::kUint8);
  Scene scene;
  const render::Frame frame = render("labels_default", json::object(), volume, &scene);
  EXPECT_EQ(scene.interpolation, Interpolation::kNearest);
  EXPECT_TRUE(scene.shading.enabled);
  std::set<int> seen;
  int shown = 0, checked = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const glm::dvec3 rgb = pixel(frame, x, y);
      if (rgb == glm::dvec3(0.0)) continue;
      ++shown;
      std::vector<int> matches;
      bool told = false;
      for (int label = 1; label <= 3; ++label) {
        if (isShadedColour(rgb, labelColour(label - 1), told)) matches.push_back(label);
      }
      const std::string where = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): (" +
                                std::to_string(rgb.r) + ", " + std::to_string(rgb.g) + ", " + std::to_string(rgb.b) +
                                ")";
      ASSERT_FALSE(matches.empty()) << where << " is no label's colour";
      if (!told) continue;  // a highlight that saturates a channel
      ++checked;
      ASSERT_EQ(matches.size(), 1u) << where << " matches " << matches.size() << " label colours";
      seen.insert(matches.front());
    }
  EXPECT_GT(shown, frame.width * frame.height / 4);
  // Yellow and orange saturate red where they face the light: the other pixels tell.
  EXPECT_GT(checked, 0) << "pixels with no channel saturated";
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3}));
}

TEST_F(DefaultScene, ConstantVolumesShowTheBackground) {
  Volume zeros({16, 16, 16}, VoxelType::kUint8);
  Volume nan({16, 16, 16}, VoxelType::kFloat32);
  for (float& v : nan.as<float>()) v = std::numeric_limits<float>::quiet_NaN();
  nan.sanitizeNonFinite();
  for (const auto& [name, volume] : {std::pair<const char*, const Volume*>{"zeros", &zeros}, {"nan", &nan}}) {
    const render::Frame frame = render(name, json::object(), *volume);
    for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
      ASSERT_EQ(glm::dvec4(frame.rgba[i], frame.rgba[i + 1], frame.rgba[i + 2], frame.rgba[i + 3]),
                glm::dvec4(0, 0, 0, 1))
          << name << " pixel " << i / 4;
    }
  }
  // A scene that sets its window (the value at its top) and transfer function gets what it asks.
  const json asked = {{"window", {-1, 0}},
                      {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 1, 0.5, 0.25, 1}}}}}};
  const render::Frame frame = render("zeros_asked", asked, zeros);
  EXPECT_NEAR(pixel(frame, 48, 48).r, 1.0, 1e-6);
  EXPECT_NEAR(pixel(frame, 48, 48).g, 0.5, 1e-6);
}

// `--set transfer_function.preset=NAME` shows something with every preset, on CT and MR
// data alike: some pixels lit, not all of them.
TEST_F(DefaultScene, EveryPresetShowsCtAndMrData) {
  const Volume ct = madeBall({40, 40, 40}, VoxelType::kFloat32, {20, 20, 20}, 12.0, -1000.0, 900.0, 50.0, 50.0);
  const Volume mr = madeBall({40, 40, 40}, VoxelType::kUint8, {20, 20, 20}, 12.0, 3.0, 180.0, 3.0, 3.0);
  for (const TransferPreset& preset : transferPresets()) {
    for (const auto& [modality, volume] :
         {std::pair<const char*, const Volume*>{"CT", &ct}, std::pair<const char*, const Volume*>{"MR", &mr}}) {
      const json keys = {{"volume", {{"modality", modality}}},
                         {"transfer_function", {{"preset", preset.name}}},
                         {"image", {{"width", 48}, {"height", 48}}}};
      const render::Frame frame = render(preset.name + "_" + modality, keys, *volume);
      int lit = 0;
      for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) lit += shows(pixel(frame, x, y)) ? 1 : 0;
      EXPECT_GT(lit, frame.width * frame.height / 20) << preset.name << " on " << modality;
      EXPECT_LT(lit, frame.width * frame.height) << preset.name << " on " << modality;
    }
  }
}

}  // namespace
}  // namespace voltra::test
