// Label maps and constant volumes: detection and the `labels` key, the categorical
// transfer function with its steps halfway between labels, and constant volumes (all
// zero, all NaN) that show nothing, with a warning naming the value.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/data_defaults.hpp"
#include "scene/label_transfer.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

using nlohmann::json;

Scene fileScene(const json& keys = json::object()) {
  json document = {{"volume", {{"file", "labels.nii.gz"}}}};
  document.merge_patch(keys);
  return parseScene(document, "/");
}

// Labels 0 (background), 1, 2 and 3 in slabs along x.
Volume slabs(VoxelType type) {
  Volume volume({48, 16, 16}, type);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 48; ++x) volume.setRawValue(volume.index(x, y, z), y < 4 ? 0 : 1 + x / 16);
  return volume;
}

TEST(LabelDefaults, ALabelMapIsShownAsLabels) {
  const Volume volume = slabs(VoxelType::kUint8);
  Scene scene = fileScene();
  const DataDescription data = resolveDefaults(scene, volume);
  EXPECT_EQ(data.text, "label map, 3 labels");
  EXPECT_EQ(data.labels, 3u);
  EXPECT_EQ(scene.interpolation, Interpolation::kNearest);
  EXPECT_EQ(scene.window, std::optional(glm::dvec2(-0.5, 3.5)));
  const TransferFunction expected = labelTransferFunction({0, 1, 2, 3});
  ASSERT_EQ(scene.transferFunction.points().size(), expected.points().size());
  for (double label : {0.0, 1.0, 2.0, 3.0}) {
    const glm::dvec4 rgba = scene.transferFunction.evaluate((label + 0.5) / 4.0);
    EXPECT_EQ(rgba.a, label == 0.0 ? 0.0 : kLabelOpacity) << label;
    if (label > 0.0) {
      EXPECT_EQ(glm::dvec3(rgba), labelColour(int(label) - 1)) << label;
    }
  }
  // The scene's own keys win; `labels: false` shows the numbers as measurements.
  Scene trilinear = fileScene({{"interpolation", "trilinear"}});
  resolveDefaults(trilinear, volume);
  EXPECT_EQ(trilinear.interpolation, Interpolation::kTrilinear);
  Scene off = fileScene({{"labels", false}});
  EXPECT_EQ(resolveDefaults(off, volume).labels, 0u);
  EXPECT_EQ(off.interpolation, Interpolation::kTrilinear);
  EXPECT_EQ(off.transferFunction.points().size(), TransferFunction::ramp().points().size());
}

TEST(LabelDefaults, LabelsKeyForcesOrRefuses) {
  // An 8-bit ramp is measurements by detection, labels when the scene says so.
  const Volume ramp = generateVolume("ramp", {16, 4, 4}, 1.0, VoxelType::kUint8);
  Scene detected = fileScene();
  EXPECT_EQ(resolveDefaults(detected, ramp).labels, 0u);
  Scene forced = fileScene({{"labels", true}});
  EXPECT_EQ(resolveDefaults(forced, ramp).labels, 16u);
  EXPECT_EQ(forced.interpolation, Interpolation::kNearest);
  // Values that are not integers cannot be labels.
  Scene impossible = fileScene({{"labels", true}});
  EXPECT_THROW(resolveDefaults(impossible, generateVolume("ramp", {16, 4, 4})), Error);
  EXPECT_EQ(fileScene({{"labels", "auto"}}).labels, std::nullopt);
  try {
    fileScene({{"labels", "yes"}});
    ADD_FAILURE() << "labels: \"yes\" was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("labels: expected true, false or \"auto\""), std::string::npos)
        << error.what();
  }
  // The report's settings say what was chosen.
  EXPECT_EQ(sceneToJson(forced)["labels"], true);
}

// Steps halfway between labels, whatever their spacing, and a table large enough that its
// lookup at each label's value reads only that label's entries.
TEST(LabelTransfer, StepsLieHalfwayAndTheTableHoldsEveryLabel) {
  const std::vector<double> labels{0, 1, 2, 7, 1000, 2035};
  const glm::dvec2 window = labelWindow(labels);
  EXPECT_EQ(window, glm::dvec2(-0.5, 2035.5));
  const TransferFunction function = labelTransferFunction(labels);
  auto windowed = [&](double v) { return (v - window.x) / (window.y - window.x); };
  const int size = labelTableSize(labels, 4096, 16384);
  const TransferLut lut = bakeTransferLut(function, size, 1.0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    SCOPED_TRACE(labels[i]);
    const glm::dvec4 expected = function.evaluate(windowed(labels[i]));
    const double below = i > 0 ? 0.5 * (labels[i] - labels[i - 1]) : 0.5;
    const double above = i + 1 < labels.size() ? 0.5 * (labels[i + 1] - labels[i]) : 0.5;
    // Constant over the label's interval, up to the steps.
    EXPECT_EQ(function.evaluate(windowed(labels[i] - 0.99 * below)), expected);
    EXPECT_EQ(function.evaluate(windowed(labels[i] + 0.99 * above)), expected);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(lut.lookup(windowed(labels[i]))[c], expected[c], 1e-6);
  }
  // Label 0 is clear and takes the next label's colour: no colour step where nothing shows.
  EXPECT_EQ(function.evaluate(windowed(0)).a, 0.0);
  EXPECT_EQ(glm::dvec3(function.evaluate(windowed(0))), labelColour(0));
  // The palette repeats after its twentieth colour.
  EXPECT_EQ(labelColour(kLabelPaletteSize + 3), labelColour(3));
  EXPECT_NE(labelColour(0), labelColour(1));
}

TEST(ConstantDefaults, AConstantVolumeShowsNothingAndSaysSo) {
  // An anonymised scan: every voxel 0.
  const Volume zeros = generateVolume("constant", {8, 8, 8}, 0.0, VoxelType::kUint8);
  Scene scene = fileScene();
  const DataDefaults data = applyDataDefaults(scene, zeros, {0, 0, -1});
  EXPECT_EQ(data.description.text, "constant (0)");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0], "volume is constant (0): nothing to show");
  EXPECT_EQ(scene.window, std::optional(glm::dvec2(0, 1)));
  EXPECT_EQ(scene.transferFunction.evaluate(0.0).a, 0.0);
  // Every voxel NaN, or infinite: named as such, not by the 0 that replaced them.
  for (const auto& [value, name] : {std::pair{std::numeric_limits<float>::quiet_NaN(), "NaN"},
                                    std::pair{std::numeric_limits<float>::infinity(), "inf"}}) {
    Volume volume({4, 4, 4}, VoxelType::kFloat32);
    for (std::size_t i = 0; i < volume.voxelCount(); ++i) volume.as<float>()[i] = value;
    volume.sanitizeNonFinite();
    Scene nonFinite = fileScene();
    const DataDefaults defaults = applyDataDefaults(nonFinite, volume, {0, 0, -1});
    ASSERT_EQ(defaults.warnings.size(), 1u) << name;
    EXPECT_EQ(defaults.warnings[0], std::string("volume is constant (") + name + "): nothing to show");
  }
  // A scene that sets its window and transfer function renders as it asks, without a word.
  Scene asked =
      fileScene({{"window", {-1, 0}}, {"transfer_function", {{"points", {{0, 1, 1, 1, 1}, {1, 1, 1, 1, 1}}}}}});
  EXPECT_TRUE(applyDataDefaults(asked, zeros, {0, 0, -1}).warnings.empty());
  EXPECT_EQ(asked.window, std::optional(glm::dvec2(-1, 0)));
  // So does one whose transfer function shows the bottom of the default window.
  Scene opaque = fileScene({{"transfer_function", {{"points", {{0, 1, 0, 0, 0.5}, {1, 1, 0, 0, 0.5}}}}}});
  EXPECT_TRUE(applyDataDefaults(opaque, zeros, {0, 0, -1}).warnings.empty());
}

}  // namespace
}  // namespace voltra
