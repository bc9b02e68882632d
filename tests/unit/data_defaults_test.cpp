// The defaults a scene takes from its data, per mode, on volumes made here: presets by
// modality, MIP windows that do not saturate, shaded isosurfaces on the object's boundary,
// label maps, constant volumes, and a camera that frames the object rather than its box.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/data_defaults.hpp"
#include "scene/framing.hpp"
#include "scene/label_transfer.hpp"
#include "scene/presets.hpp"
#include "scene/scene_json.hpp"
#include "support/made_volumes.hpp"
#include "volume/column_extrema.hpp"
#include "volume/generate.hpp"
#include "volume/value_histogram.hpp"

namespace voltra {
namespace {

using nlohmann::json;

// A scene naming a file (never read: the volume is made here) with `keys` merged in.
Scene fileScene(const json& keys = json::object(), const json& volumeKeys = json::object()) {
  json document = {{"volume", {{"file", "scan.nii.gz"}}}};
  if (volumeKeys.is_object()) document["volume"].merge_patch(volumeKeys);
  if (keys.is_object()) document.merge_patch(keys);
  return parseScene(document, "/");
}

// A centred ball of radius 0.3 of the box, int16.
Volume ball(glm::ivec3 dims, double background, double object, double noise) {
  return test::madeBall(dims, VoxelType::kInt16, glm::dvec3(dims) * 0.5, 0.3 * dims.x, background, object, noise,
                        noise);
}

void expectPoints(const TransferFunction& actual, const TransferFunction& expected, const std::string& what) {
  ASSERT_EQ(actual.points().size(), expected.points().size()) << what;
  for (std::size_t i = 0; i < actual.points().size(); ++i) {
    EXPECT_EQ(actual.points()[i].value, expected.points()[i].value) << what << " point " << i;
    EXPECT_EQ(actual.points()[i].rgba, expected.points()[i].rgba) << what << " point " << i;
  }
}

TEST(DataDefaults, CtTakesTheBonePresetAndMrTheMrPreset) {
  const Volume ct = ball({32, 32, 32}, -1000.0, 700.0, 30.0);
  Scene ctScene = fileScene({}, {{"modality", "CT"}});
  EXPECT_EQ(resolveDefaults(ctScene, ct).text, "CT in Hounsfield units");
  const TransferPreset& bone = *findTransferPreset("ct-bone");
  expectPoints(ctScene.transferFunction, bone.function, "CT");
  EXPECT_EQ(ctScene.window, bone.window);

  const Volume mr = ball({32, 32, 32}, 5.0, 300.0, 5.0);
  Scene mrScene = fileScene({}, {{"patient_frame", true}});
  EXPECT_EQ(resolveDefaults(mrScene, mr).text, "MR");
  expectPoints(mrScene.transferFunction, findTransferPreset("mr-default")->function, "MR");
  Scene namedMr = fileScene({}, {{"modality", "MR"}});
  resolveDefaults(namedMr, mr);
  expectPoints(namedMr.transferFunction, findTransferPreset("mr-default")->function, "modality MR");

  // A scan in patient coordinates stored in HU without a rescale or a modality (a NIfTI
  // CT): its air at -1024 says CT; the same values outside patient coordinates do not.
  Scene unnamed = fileScene({}, {{"patient_frame", true}});
  const Volume huCt = ball({32, 32, 32}, -1000.0, 700.0, 24.0);
  EXPECT_EQ(resolveDefaults(unnamed, huCt).text, "CT in Hounsfield units");
  expectPoints(unnamed.transferFunction, bone.function, "CT without a modality");
  Scene notPatient = fileScene();
  EXPECT_EQ(resolveDefaults(notPatient, huCt).text, "measurements (no modality)");

  // Without a modality or patient coordinates: the grey ramp over the data's percentiles.
  Scene plain = fileScene();
  EXPECT_EQ(resolveDefaults(plain, mr).text, "measurements (no modality)");
  expectPoints(plain.transferFunction, TransferFunction::ramp(), "plain");
  const ValueHistogram histogram(mr);
  EXPECT_EQ(plain.window, std::optional(glm::dvec2(histogram.percentile(0.005), histogram.percentile(0.995))));

  // MIP and MinIP take the opaque grey of mip-grey, whatever the modality.
  for (const char* mode : {"mip", "minip"}) {
    Scene mip = fileScene({{"mode", mode}}, {{"modality", "CT"}});
    resolveDefaults(mip, ct);
    expectPoints(mip.transferFunction, findTransferPreset("mip-grey")->function, mode);
  }
}

// `--set transfer_function.preset=NAME` works with every preset on CT and on MR data: the
// CT presets' windows are Hounsfield units, so on other data the window is the data's.
TEST(DataDefaults, EveryPresetGetsAWindowThatFitsTheData) {
  const Volume ct = ball({24, 24, 24}, -1000.0, 700.0, 30.0);
  const Volume mr = ball({24, 24, 24}, 5.0, 300.0, 5.0);
  const ValueHistogram mrHistogram(mr);
  const glm::dvec2 mrWindow(mrHistogram.percentile(0.005), mrHistogram.percentile(0.995));
  for (const TransferPreset& preset : transferPresets()) {
    SCOPED_TRACE(preset.name);
    json overrides = json::object();
    applyOverride(overrides, "transfer_function.preset=" + preset.name);
    Scene onMr = fileScene(overrides, {{"patient_frame", true}});
    resolveDefaults(onMr, mr);
    expectPoints(onMr.transferFunction, preset.function, "MR");
    EXPECT_EQ(onMr.window, std::optional(mrWindow));
    Scene onCt = fileScene(overrides, {{"modality", "CT"}});
    resolveDefaults(onCt, ct);
    EXPECT_EQ(*onCt.window, preset.window.value_or(kCtWindow));
  }
  // An explicit window wins over the preset's.
  Scene explicitWindow =
      fileScene({{"transfer_function", {{"preset", "ct-lung"}}}, {"window", {0, 10}}}, {{"modality", "CT"}});
  resolveDefaults(explicitWindow, ct);
  EXPECT_EQ(explicitWindow.window, std::optional(glm::dvec2(0, 10)));
}

// The fraction of the columns along z showing anything (maximum above `lo`) whose maximum
// reaches `hi`, by brute force: what saturates in a MIP down the z axis.
double saturatedColumns(const Volume& volume, double lo, double hi) {
  const glm::ivec3 dims = volume.dims();
  int shown = 0, saturated = 0;
  for (int y = 0; y < dims.y; ++y)
    for (int x = 0; x < dims.x; ++x) {
      double maximum = -std::numeric_limits<double>::infinity();
      for (int z = 0; z < dims.z; ++z) maximum = std::max(maximum, volume.rawValueAt({x, y, z}));
      shown += maximum > lo ? 1 : 0;
      saturated += maximum >= hi ? 1 : 0;
    }
  return double(saturated) / double(shown);
}

TEST(DataDefaults, MipWindowSaturatesFewPixelsOfALongBrightTail) {
  const Volume volume = test::madeBrightTail({48, 48, 48});
  Scene composite = fileScene();
  resolveDefaults(composite, volume);
  // The composite window's top (its 99.5th percentile) lies inside the tail: a MIP with it
  // would be white in as many pixels as a brain MRI's (15 to 45%).
  EXPECT_GT(saturatedColumns(volume, composite.window->x, composite.window->y), 0.15);
  Scene mip = fileScene({{"mode", "mip"}});
  resolveDefaults(mip, volume);
  EXPECT_EQ(mip.window->x, composite.window->x);
  EXPECT_LT(saturatedColumns(volume, mip.window->x, mip.window->y), 0.01);
  EXPECT_EQ(mip.window->y, columnExtremePercentile(volume, 2, ColumnExtreme::kMaximum, mip.window->x, 0.995));
  // MinIP, the mirror: the bottom from the columns' minima.
  Scene minip = fileScene({{"mode", "minip"}});
  resolveDefaults(minip, volume);
  EXPECT_EQ(minip.window->y, composite.window->y);
  EXPECT_EQ(minip.window->x, columnExtremePercentile(volume, 2, ColumnExtreme::kMinimum, minip.window->y, 0.995));
  // A window the scene sets stays.
  Scene given = fileScene({{"mode", "mip"}, {"window", {0, 50}}});
  resolveDefaults(given, volume);
  EXPECT_EQ(given.window, std::optional(glm::dvec2(0, 50)));
}

TEST(DataDefaults, IsosurfacesAreShadedOnTheObjectsBoundary) {
  const Volume volume = ball({32, 32, 32}, 20.0, 400.0, 15.0);
  Scene iso = fileScene({{"mode", "isosurface"}});
  resolveDefaults(iso, volume);
  EXPECT_TRUE(iso.shading.enabled);
  // Otsu's threshold between the background (5..35) and the ball (385..415).
  const double raw = iso.window->x + iso.iso * (iso.window->y - iso.window->x);
  EXPECT_GT(raw, 35.0);
  EXPECT_LT(raw, 385.0);
  // The scene's own choices stay.
  Scene flat = fileScene({{"mode", "isosurface"}, {"shading", false}, {"iso", 0.8}});
  resolveDefaults(flat, volume);
  EXPECT_FALSE(flat.shading.enabled);
  EXPECT_EQ(flat.iso, 0.8);
  Scene object = fileScene({{"mode", "isosurface"}, {"shading", {{"ks", 0}}}});
  resolveDefaults(object, volume);
  EXPECT_TRUE(object.shading.enabled);
  EXPECT_EQ(object.shading.ks, 0.0);
  // Generated test signals keep iso 0.5; every isosurface is shaded unless told otherwise.
  Scene generated =
      parseScene({{"volume", {{"generate", "sphere"}, {"size", {8, 8, 8}}}}, {"mode", "isosurface"}}, "/");
  resolveDefaults(generated, generateVolume("sphere", {8, 8, 8}));
  EXPECT_EQ(generated.iso, 0.5);
  EXPECT_TRUE(generated.shading.enabled);
}

// Composite scenes are shaded where the data has surfaces: a ball's sharp boundary, not a
// smooth field (the simulations of ../shared/data), and never against the scene's word.
TEST(DataDefaults, CompositeIsShadedWhereTheDataHasSurfaces) {
  const Volume sharp = ball({32, 32, 32}, 0.0, 400.0, 20.0);
  Volume smooth({32, 32, 32}, VoxelType::kFloat32);
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5 - 16.0) / 8.0;
        smooth.setRawValue(smooth.index(x, y, z), std::exp(-glm::dot(p, p)));
      }
  Scene shaded = fileScene();
  resolveDefaults(shaded, sharp);
  EXPECT_TRUE(shaded.shading.enabled);
  EXPECT_TRUE(hasSurfaces(sharp, *shaded.window));
  Scene flat = fileScene();
  resolveDefaults(flat, smooth);
  EXPECT_FALSE(flat.shading.enabled);
  EXPECT_FALSE(hasSurfaces(smooth, *flat.window));
  Scene told = fileScene({{"shading", false}});
  resolveDefaults(told, sharp);
  EXPECT_FALSE(told.shading.enabled);
  // Other modes are not shaded by it (a MIP has no surface).
  Scene mip = fileScene({{"mode", "mip"}});
  resolveDefaults(mip, sharp);
  EXPECT_FALSE(mip.shading.enabled);
}

}  // namespace
}  // namespace voltra
