// The per-scene plan without a device: what each scene gets (brick size, atlas slots, value
// atlas, encodings, sampler addressing, variant), the refusals naming why, the device
// limits respected, and the plan's settings planning to themselves.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plan/scene_plan.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

using nlohmann::json;

constexpr PlanLimits kLavapipeLike{.maxImageDimension3D = 2048, .maxMemoryAllocationSize = uint64_t(1) << 31};

struct Planned {
  Scene scene;
  ScenePlan plan;
};

// `overrides` merged over a small scene of a generated volume.
Planned plan(const json& overrides, const std::string& type = "uint8", glm::ivec3 size = {40, 40, 40},
             PlanLimits limits = kLavapipeLike, int expectedFrames = 0) {
  json document = {{"volume", {{"generate", "blobs"}, {"size", {size.x, size.y, size.z}}, {"type", type}}}};
  if (overrides.is_object()) document.merge_patch(overrides);  // {} is null, which would replace it
  Scene scene = parseScene(document, ".");
  const Volume volume = generateVolume("blobs", size, 1.0, scene.volume.type);
  resolveDefaults(scene, volume);
  const ClassificationTables tables = bakeClassificationTables(scene, volume);
  const CellRanges cells = computeCellRanges(volume, kCellSize, cellMargin(scene));
  ScenePlan result = planScene({.scene = scene,
                                .volume = volume,
                                .tables = tables,
                                .cells = cells,
                                .limits = limits,
                                .expectedFrames = expectedFrames});
  return {scene, result};
}

std::string refusal(const json& overrides, const std::string& type = "uint8", PlanLimits limits = kLavapipeLike) {
  try {
    plan(overrides, type, {40, 40, 40}, limits);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(ScenePlan, UnshadedCompositeOfUint8TakesCornersInOneWholeVolumeSlot) {
  const Planned p = plan({});
  EXPECT_EQ(p.plan.valueAtlas, ValueAtlas::kCorners);
  EXPECT_EQ(p.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kCorners8});
  EXPECT_TRUE(p.plan.bricks.wholeVolume);
  EXPECT_EQ(p.plan.bricks.brickSize, 32);
  EXPECT_EQ(p.plan.variant.cornerBits, 8);
  EXPECT_TRUE(p.plan.variant.wholeVolumeAtlas);
  EXPECT_FALSE(p.plan.clampToBorder);  // corners are loaded, not sampled
}

TEST(ScenePlan, OneFrameTakesTheVoxelAtlasUnlessCornersAreAskedFor) {
  EXPECT_EQ(plan({}, "uint8", {40, 40, 40}, kLavapipeLike, 1).plan.valueAtlas, ValueAtlas::kVoxels);
  EXPECT_EQ(plan({}, "uint8", {40, 40, 40}, kLavapipeLike, 2).plan.valueAtlas, ValueAtlas::kCorners);
  EXPECT_EQ(plan({{"value_atlas", "corners"}}, "uint8", {40, 40, 40}, kLavapipeLike, 1).plan.valueAtlas,
            ValueAtlas::kCorners);
}

TEST(ScenePlan, EightBitVoxelAtlasesClampToTheBorder) {
  const Planned r8 = plan({{"value_atlas", "voxels"}});
  EXPECT_EQ(r8.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kValue8});
  EXPECT_TRUE(r8.plan.clampToBorder);
  const Planned r16 = plan({{"value_atlas", "voxels"}}, "uint16");
  EXPECT_EQ(r16.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kValue16});
  EXPECT_FALSE(r16.plan.clampToBorder);
}

TEST(ScenePlan, MipBuildsNoGradientCodeAndKeepsASlotPerBrick) {
  const Planned p = plan({{"mode", "mip"}, {"shading", true}}, "float32");
  EXPECT_EQ(p.plan.variant.mode, shader::kModeMip);
  EXPECT_FALSE(p.plan.variant.shading);
  EXPECT_EQ(p.plan.variant.gradientSource, shader::kGradientNone);
  EXPECT_EQ(p.plan.bricks.apron, 1);
  EXPECT_FALSE(p.plan.bricks.wholeVolume);
  EXPECT_EQ(p.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kValueFloat});
}

TEST(ScenePlan, ShadingReadsWhatItsGradientMethodNeeds) {
  const Planned stored = plan({{"shading", true}}, "uint16");
  EXPECT_EQ(stored.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kValueGradient16});
  EXPECT_EQ(stored.plan.bricks.apron, 1);
  EXPECT_EQ(stored.plan.valueAtlas, ValueAtlas::kVoxels);  // stored gradients are not corners
  const Planned onTheFly = plan({{"shading", true}, {"gradient", "on_the_fly"}}, "uint16");
  EXPECT_EQ(onTheFly.plan.encodings, std::vector<AtlasEncoding>{AtlasEncoding::kCorners16});
  EXPECT_EQ(onTheFly.plan.bricks.apron, 2);
  const Planned pre = plan({{"shading", true}, {"classification", "pre"}}, "uint16");
  EXPECT_EQ(pre.plan.encodings,
            (std::vector<AtlasEncoding>{AtlasEncoding::kClassified16, AtlasEncoding::kValueGradient16}));
  EXPECT_EQ(pre.plan.variant.cornerBits, 0);
}

TEST(ScenePlan, ForcedLayoutsThatCannotServeAreRefusedWithTheReason) {
  EXPECT_NE(refusal({{"mode", "mip"}, {"atlas_slots", "whole_volume"}}).find("composite only"), std::string::npos);
  EXPECT_NE(refusal({{"value_atlas", "corners"}}, "float32").find("uint8, uint16 and int16"), std::string::npos);
  EXPECT_NE(refusal({{"value_atlas", "corners"}, {"interpolation", "nearest"}}).find("trilinear"), std::string::npos);
  EXPECT_NE(refusal({{"value_atlas", "corners"}, {"shading", true}}).find("stored gradients"), std::string::npos);
  EXPECT_NE(refusal({{"classification", "pre"}, {"mode", "mip"}}).find("composite only"), std::string::npos);
  EXPECT_NE(refusal({{"step", 1e-6}}).find("2^24"), std::string::npos);
  for (const char* chart : {"histogram2d", "histogram_intensity", "histogram_gradient"})
    EXPECT_NE(refusal({{"render_mode", chart}}).find("chart of the histogram"), std::string::npos) << chart;
}

TEST(ScenePlan, TransitionsChooseTheRaycastersSplitRule) {
  const Planned still = plan({});
  EXPECT_EQ(still.plan.variant.keep, shader::kKeepAll);
  EXPECT_FALSE(still.plan.variant.crop);
  const Planned byZ = plan({{"animation", {{"to", "histogram2d"}}}});
  EXPECT_TRUE(byZ.plan.variant.crop);
  EXPECT_EQ(byZ.plan.variant.keep, shader::kKeepByIntensity);  // only to keep nothing at the end
  EXPECT_EQ(byZ.scene.renderMode, RenderMode::kHybrid);
  const Planned byGradient = plan({{"animation", {{"to", "histogram2d"}, {"delay", {{"attribute", "gradient"}}}}}});
  EXPECT_FALSE(byGradient.plan.variant.crop);
  EXPECT_EQ(byGradient.plan.variant.keep, shader::kKeepByGradient);
  EXPECT_EQ(byGradient.plan.variant.gradientSource, shader::kGradientStored);  // unshaded, yet the split reads it
  EXPECT_FALSE(byZ.plan.variant.highlight);
  const json lines = {{"select", {{"window", {0, 1}}}}};
  EXPECT_FALSE(plan({{"animation", {{"to", "histogram2d"}}}, {"trajectories", lines}}).plan.variant.highlight);
  json tinted = lines;
  tinted["highlight"] = true;
  EXPECT_TRUE(plan({{"animation", {{"to", "histogram2d"}}}, {"trajectories", tinted}}).plan.variant.highlight);
}

TEST(ScenePlan, TransitionsTheSplitCannotDrawAreRefusedWithTheReason) {
  const nlohmann::json animation = {{"from", "volume"}, {"to", "histogram2d"}};
  EXPECT_EQ(refusal({{"animation", animation}}), "");
  EXPECT_NE(refusal({{"animation", animation}, {"render_mode", "raycast"}}).find("render_mode \"hybrid\""),
            std::string::npos);
  EXPECT_NE(refusal({{"animation", animation}, {"splats", {{"blend", "sorted"}}}}).find("\"sorted\""),
            std::string::npos);
  nlohmann::json cells = animation;
  cells["split"] = "cells";
  EXPECT_NE(refusal({{"animation", cells}}).find("\"cells\""), std::string::npos);
}

TEST(ScenePlan, SelectionsSplitByTheirMaskAndCoordinateDelaysCompareCoordinates) {
  nlohmann::json sphere = {{"from", "volume"}, {"to", "histogram2d"}};  // delayed by z
  sphere["select"] = {{"sphere", {{"centre", {1, 1, 1}}, {"diameter", 2}}}};
  const Planned byZ = plan({{"animation", sphere}});
  EXPECT_EQ(byZ.plan.variant.keep, shader::kKeepByCoordinate);
  EXPECT_FALSE(byZ.plan.variant.crop);  // a crop would take the unselected voxels of the departed planes
  EXPECT_TRUE(byZ.plan.variant.selectionMask);
  nlohmann::json window = sphere;
  window["select"] = {{"window", {0, 1}}};
  const Planned windowByZ = plan({{"animation", window}});
  EXPECT_EQ(windowByZ.plan.variant.keep, shader::kKeepByCoordinate);
  EXPECT_FALSE(windowByZ.plan.variant.selectionMask);
  sphere["delay"] = {{"attribute", "intensity"}};
  const Planned byIntensity = plan({{"animation", sphere}});
  EXPECT_EQ(byIntensity.plan.variant.keep, shader::kKeepByIntensity);
  EXPECT_TRUE(byIntensity.plan.variant.selectionMask);
  EXPECT_FALSE(plan({{"animation", {{"to", "histogram2d"}}}}).plan.variant.selectionMask);
  EXPECT_TRUE(plan({{"animation", {{"to", "histogram2d"}}}}).plan.variant.crop);  // no selection: the crop
}

TEST(ScenePlan, DeviceLimitsDecideTheLayout) {
  // A whole-volume slot of 42 texels per side does not fit a 32-texel 3D image.
  const PlanLimits small{.maxImageDimension3D = 32, .maxMemoryAllocationSize = uint64_t(1) << 31};
  EXPECT_FALSE(plan({}, "uint8", {40, 40, 40}, small).plan.bricks.wholeVolume);
  EXPECT_NE(refusal({{"atlas_slots", "whole_volume"}}, "uint8", small).find("maxImageDimension3D=32"),
            std::string::npos);
  // Corners of every brick (8 bytes a texel) beyond what one allocation takes: voxels.
  const PlanLimits tiny{.maxImageDimension3D = 2048, .maxMemoryAllocationSize = 100000};
  EXPECT_EQ(plan({}, "uint8", {40, 40, 40}, tiny).plan.valueAtlas, ValueAtlas::kVoxels);
  EXPECT_NE(refusal({{"value_atlas", "corners"}}, "uint8", tiny).find("allocates at once"), std::string::npos);
}

TEST(ScenePlan, LargeBricksHoldOneOccupancyBox) {
  EXPECT_TRUE(plan({{"brick_size", 64}, {"atlas_slots", "per_brick"}}).plan.variant.occupancyParts);
  EXPECT_FALSE(plan({{"brick_size", 128}, {"atlas_slots", "per_brick"}}).plan.variant.occupancyParts);
}

TEST(ScenePlan, PlannedSettingsPlanToTheSamePlan) {
  for (const json& overrides : {json::object(), json{{"mode", "mip"}}, json{{"shading", true}, {"step", 1.0}},
                                json{{"atlas_slots", "per_brick"}, {"step", 0.25}}}) {
    const Planned first = plan(overrides);
    const Scene settings = plannedSettings(first.scene, first.plan);
    ASSERT_TRUE(settings.brickSize.has_value());
    EXPECT_NE(settings.valueAtlas, ValueAtlas::kAuto);
    EXPECT_NE(settings.atlasSlots, AtlasSlots::kAuto);
    // Through the report's JSON and back: the same plan.
    json document = sceneToJson(settings);
    const Planned again = plan(document);
    EXPECT_EQ(again.plan.bricks.brickSize, first.plan.bricks.brickSize) << overrides;
    EXPECT_EQ(again.plan.bricks.wholeVolume, first.plan.bricks.wholeVolume) << overrides;
    EXPECT_EQ(again.plan.valueAtlas, first.plan.valueAtlas) << overrides;
    EXPECT_EQ(again.plan.variant, first.plan.variant) << overrides;
  }
}

TEST(ScenePlan, EditedScenesKeepThePlansAtlas) {
  const Planned p = plan({});
  Scene edited = p.scene;
  edited.step = 0.25;
  const RaycastVariant variant = plannedVariant(edited, nullptr, p.plan);
  EXPECT_EQ(variant.cornerBits, p.plan.variant.cornerBits);
  EXPECT_EQ(variant.wholeVolumeAtlas, p.plan.variant.wholeVolumeAtlas);
  EXPECT_FALSE(variant.exactTransfer);
}

}  // namespace
}  // namespace voltra
