// The scene file: strict validation with messages naming the key, --set overrides,
// data-dependent defaults, transfer-function presets.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/output_precision.hpp"
#include "scene/presets.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

using nlohmann::json;

json minimal() { return json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}})"); }

std::string errorOf(const json& document) {
  try {
    parseScene(document, ".");
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(SceneJson, ParsesEveryKey) {
  const json document = json::parse(R"({
    "volume": {"file": "data.raw", "dims": [4, 5, 6], "type": "int16", "spacing": [1, 2, 3], "origin": [-1, 0, 1]},
    "window": [-100, 300], "mode": "isosurface", "iso": 0.3, "step": 0.25, "interpolation": "nearest",
    "jitter": true, "jitter_seed": 5, "early_termination": 0.95,
    "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]},
    "camera": {"projection": "orthographic", "eye": [0, 0, 10], "target": [0, 0, 0], "up": [0, 1, 0],
               "fov_deg": 45, "ortho_height": 20},
    "light": {"type": "directional", "direction": [0, 0, 2]},
    "shading": {"ka": 0.1, "kd": 0.8, "ks": 0.2, "shininess": 5},
    "image": {"width": 32, "height": 16, "background": [0.1, 0.2, 0.3, 1]},
    "classification": "post", "gradient": "on_the_fly", "gradient_opacity": 2, "brick_size": 16,
    "empty_space_skipping": false, "tile": [16, 4], "lut_size": 256, "transfer_evaluation": "table",
    "value_atlas": "corners", "atlas_slots": "whole_volume"})");
  const Scene scene = parseScene(document, "/scenes");
  EXPECT_EQ(scene.volume.file, std::filesystem::path("/scenes/data.raw"));
  EXPECT_EQ(scene.volume.dims, glm::ivec3(4, 5, 6));
  EXPECT_EQ(scene.volume.type, VoxelType::kInt16);
  EXPECT_EQ(scene.mode, BlendMode::kIsosurface);
  EXPECT_EQ(scene.interpolation, Interpolation::kNearest);
  EXPECT_EQ(*scene.earlyTermination, 0.95);
  EXPECT_EQ(scene.camera.projection, Projection::kOrthographic);
  EXPECT_EQ(scene.light.type, LightType::kDirectional);
  EXPECT_DOUBLE_EQ(scene.light.direction.z, 1.0);  // normalized
  EXPECT_TRUE(scene.shading.enabled);
  EXPECT_EQ(scene.gradient, GradientMethod::kOnTheFly);
  EXPECT_EQ(scene.tile, glm::ivec2(16, 4));
  EXPECT_FALSE(scene.emptySpaceSkipping);
  EXPECT_EQ(scene.transferEvaluation, TransferEvaluation::kTable);
  EXPECT_EQ(scene.valueAtlas, ValueAtlas::kCorners);
  EXPECT_EQ(parseScene(minimal(), ".").valueAtlas, ValueAtlas::kAuto);
  EXPECT_EQ(scene.atlasSlots, AtlasSlots::kWholeVolume);
  EXPECT_EQ(parseScene(minimal(), ".").atlasSlots, AtlasSlots::kAuto);
  // The report's settings parse back to the same scene.
  const Scene again = parseScene(sceneToJson(scene), "/");
  EXPECT_EQ(again.step, scene.step);
  EXPECT_EQ(again.transferFunction.points().size(), 2u);
  EXPECT_EQ(again.brickSize, 16);
  EXPECT_EQ(again.transferEvaluation, TransferEvaluation::kTable);
  EXPECT_EQ(again.valueAtlas, ValueAtlas::kCorners);
  EXPECT_EQ(again.atlasSlots, AtlasSlots::kWholeVolume);
}

TEST(SceneJson, BrickSizeIsAutoUnlessGiven) {
  EXPECT_FALSE(parseScene(minimal(), ".").brickSize.has_value());
  json automatic = minimal();
  automatic["brick_size"] = "auto";
  const Scene scene = parseScene(automatic, ".");
  EXPECT_FALSE(scene.brickSize.has_value());
  EXPECT_EQ(sceneToJson(scene)["brick_size"], "auto");
  for (const json& bad : {json("large"), json(24), json(512), json(4), json(32.5)}) {
    json wrong = minimal();
    wrong["brick_size"] = bad;
    EXPECT_NE(errorOf(wrong).find("brick_size"), std::string::npos) << bad << ": " << errorOf(wrong);
  }
}

// "auto" (the default) leaves the threshold to the output; a number, true or false is the
// scene's own and stays whatever the output.
TEST(SceneJson, EarlyTerminationIsAutoUnlessGiven) {
  Scene scene = parseScene(minimal(), ".");
  EXPECT_TRUE(scene.earlyTerminationAuto);
  EXPECT_EQ(scene.earlyTermination, kDefaultEarlyTermination);
  EXPECT_EQ(sceneToJson(scene)["early_termination"], "auto");
  EXPECT_TRUE(parseScene(sceneToJson(scene), ".").earlyTerminationAuto);
  Scene png = scene, exr = scene;
  resolveEarlyTermination(png, OutputPrecision::kEightBit);
  resolveEarlyTermination(exr, OutputPrecision::kFloat);
  EXPECT_EQ(png.earlyTermination, 0.999);
  EXPECT_EQ(exr.earlyTermination, 0.9999);
  EXPECT_FALSE(exr.earlyTerminationAuto);
  EXPECT_EQ(sceneToJson(exr)["early_termination"], 0.9999);
  for (const auto& [value, expected] :
       {std::pair{json(0.95), std::optional<double>(0.95)}, std::pair{json(true), std::optional<double>(0.99)},
        std::pair{json(false), std::optional<double>()}}) {
    json named = minimal();
    named["early_termination"] = value;
    Scene given = parseScene(named, ".");
    EXPECT_FALSE(given.earlyTerminationAuto) << value;
    resolveEarlyTermination(given, OutputPrecision::kFloat);
    EXPECT_EQ(given.earlyTermination, expected) << value;
  }
  json wrong = minimal();
  wrong["early_termination"] = "sometimes";
  EXPECT_NE(errorOf(wrong).find("early_termination"), std::string::npos) << errorOf(wrong);
  // The value an 8-bit image holds for 0.5 is 128/255; a float image keeps it.
  EXPECT_DOUBLE_EQ(writtenValue(0.5, OutputPrecision::kEightBit), 128.0 / 255.0);
  EXPECT_DOUBLE_EQ(writtenValue(1.5, OutputPrecision::kSixteenBit), 1.0);
  EXPECT_DOUBLE_EQ(writtenValue(0.3, OutputPrecision::kFloat), 0.3);
}

TEST(SceneJson, ErrorsNameTheKey) {
  json unknown = minimal();
  unknown["camera"] = {{"fovv", 30}};
  EXPECT_NE(errorOf(unknown).find("camera.fovv: unknown key"), std::string::npos) << errorOf(unknown);
  json wrongType = minimal();
  wrongType["camera"] = {{"eye", "far away"}};
  EXPECT_NE(errorOf(wrongType).find("camera.eye: expected an array of 3 numbers"), std::string::npos);
  json badMode = minimal();
  badMode["mode"] = "xray";
  EXPECT_NE(errorOf(badMode).find("mode: \"xray\" is not one of"), std::string::npos);
  json zeroWindow = minimal();
  zeroWindow["window"] = {5, 5};
  EXPECT_NE(errorOf(zeroWindow).find("window: [5, 5] has zero width"), std::string::npos) << errorOf(zeroWindow);
  // A reversed window is not one of zero width: the message says which it is.
  json reversed = minimal();
  reversed["window"] = {200, 100};
  EXPECT_NE(errorOf(reversed).find("lo must be below hi"), std::string::npos) << errorOf(reversed);
  EXPECT_EQ(errorOf(reversed).find("zero width"), std::string::npos) << errorOf(reversed);
  json badStep = minimal();
  badStep["step"] = 0;
  EXPECT_NE(errorOf(badStep).find("step: must be > 0"), std::string::npos);
  json zeroDims = json::parse(R"({"volume": {"file": "a.raw", "dims": [4, 0, 4], "type": "uint8"}})");
  EXPECT_NE(errorOf(zeroDims).find("volume.dims[1]"), std::string::npos) << errorOf(zeroDims);
  json noType = json::parse(R"({"volume": {"file": "a.raw", "dims": [4, 4, 4]}})");
  EXPECT_NE(errorOf(noType).find("volume.type"), std::string::npos);
  json both = json::parse(R"({"volume": {"file": "a.raw", "generate": "sphere"}})");
  EXPECT_NE(errorOf(both).find("exactly one"), std::string::npos);
  EXPECT_NE(errorOf(json::parse("{}")).find("volume: missing"), std::string::npos);
  json badTf = minimal();
  badTf["transfer_function"] = {{"points", {{0, 0, 0, 0}}}};
  EXPECT_NE(errorOf(badTf).find("transfer_function.points[0]"), std::string::npos);
  json badEvaluation = minimal();
  badEvaluation["transfer_evaluation"] = "analytic";
  EXPECT_NE(errorOf(badEvaluation).find("transfer_evaluation: \"analytic\" is not one of"), std::string::npos)
      << errorOf(badEvaluation);
  json badAtlas = minimal();
  badAtlas["value_atlas"] = "bricks";
  EXPECT_NE(errorOf(badAtlas).find("value_atlas: \"bricks\" is not one of"), std::string::npos) << errorOf(badAtlas);
}

// "exact" is an error where the shader cannot evaluate the function exactly, naming why.
TEST(SceneJson, ExactTransferSaysWhyItIsNotPossible) {
  Scene scene = parseScene(minimal(), ".");
  EXPECT_TRUE(exactTransfer(scene).has_value()) << "auto: a power-of-two step";
  scene.transferEvaluation = TransferEvaluation::kExact;
  for (const auto& [change, reason] : std::vector<std::pair<std::string, std::string>>{
           {"step", "power of two"}, {"mode", "mode mip"}, {"classification", "classification pre"}}) {
    Scene changed = scene;
    if (change == "step") changed.step = 0.3;
    if (change == "mode") changed.mode = BlendMode::kMip;
    if (change == "classification") changed.classification = Classification::kPre;
    try {
      exactTransfer(changed);
      ADD_FAILURE() << change << ": expected an error";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
    }
    changed.transferEvaluation = TransferEvaluation::kAuto;
    EXPECT_FALSE(exactTransfer(changed).has_value()) << change << ": auto falls back to the table";
  }
}

TEST(SceneJson, OverridesSetNestedKeys) {
  json document = minimal();
  applyOverride(document, "camera.eye=[1,2,3]");
  applyOverride(document, "mode=mip");
  applyOverride(document, "step=0.125");
  const Scene scene = parseScene(document, ".");
  EXPECT_EQ(*scene.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(scene.mode, BlendMode::kMip);
  EXPECT_EQ(scene.step, 0.125);
  EXPECT_THROW(applyOverride(document, "noequals"), Error);
  EXPECT_THROW(applyOverride(document, "mode.sub=1"), Error);  // mode is a string, not an object
}

TEST(SceneDefaults, FrameTheVolumeAndUseItsRange) {
  Scene scene = parseScene(minimal(), ".");
  const Volume volume = generateVolume("ramp", {20, 10, 10});
  resolveDefaults(scene, volume);
  EXPECT_NEAR(scene.window->x, 0.5 / 20, 1e-6);
  EXPECT_NEAR(scene.window->y, 19.5 / 20, 1e-6);
  EXPECT_EQ(*scene.camera.target, glm::dvec3(10, 5, 5));
  EXPECT_GT(scene.camera.eye->z, 10.0);
  // Looking down -z with +y up, image x grows with world x.
  const ViewFrame frame = makeViewFrame(scene.camera, 64, 64);
  EXPECT_NEAR(frame.right.x, 1.0, 1e-12);
  EXPECT_NEAR(frame.up.y, 1.0, 1e-12);
  // An eye on the default up's axis: a defaulted up turns to -z, a given one is an error.
  Scene parallel = parseScene(minimal(), ".");
  parallel.camera.eye = glm::dvec3(0, 10, 0);
  parallel.camera.target = glm::dvec3(0);
  resolveDefaults(parallel, volume);
  EXPECT_EQ(*parallel.camera.up, glm::dvec3(0, 0, -1));
  parallel.camera.up = glm::dvec3(0, 2, 0);
  EXPECT_THROW(resolveDefaults(parallel, volume), Error);
}

// A volume in the patient frame (LPS) of the given size in millimetres.
ViewFrame defaultPatientView(glm::dvec3 extentMm) {
  Scene scene = parseScene(minimal(), ".");
  scene.volume.patientFrame = true;
  Volume volume = generateVolume("sphere", {16, 16, 16});
  volume.spacing = extentMm / 16.0;
  resolveDefaults(scene, volume);
  return makeViewFrame(scene.camera, 64, 64);
}

TEST(SceneDefaults, PatientVolumesAreSeenAsRadiologistsShowThem) {
  // A head: from the front, head up, the patient's left (+x) on the image's right.
  const ViewFrame head = defaultPatientView({180, 220, 200});
  EXPECT_NEAR(head.forward.y, 1.0, 1e-12);
  EXPECT_NEAR(head.right.x, 1.0, 1e-12);
  EXPECT_NEAR(head.up.z, 1.0, 1e-12);
  // A full-body CT: also from the front.
  EXPECT_NEAR(defaultPatientView({500, 300, 1800}).forward.y, 1.0, 1e-12);
  // An axial slab (216 x 216 x 14 mm, like enh.dcm): from the feet, anterior (-y) up, left on the right.
  const ViewFrame axial = defaultPatientView({216, 216, 14});
  EXPECT_NEAR(axial.forward.z, 1.0, 1e-12);
  EXPECT_NEAR(axial.up.y, -1.0, 1e-12);
  EXPECT_NEAR(axial.right.x, 1.0, 1e-12);
  // A sagittal slab: from the patient's left, head up.
  const ViewFrame sagittal = defaultPatientView({10, 240, 240});
  EXPECT_NEAR(sagittal.forward.x, -1.0, 1e-12);
  EXPECT_NEAR(sagittal.up.z, 1.0, 1e-12);
  // Without the patient frame the default stays the view down -z.
  Scene plain = parseScene(minimal(), ".");
  resolveDefaults(plain, generateVolume("sphere", {16, 16, 16}));
  EXPECT_NEAR(makeViewFrame(plain.camera, 64, 64).forward.z, -1.0, 1e-12);
}

TEST(SceneJson, PatientFrameIsAVolumeFileKey) {
  json document = {{"volume", {{"file", "scan.nii.gz"}, {"patient_frame", false}}}};
  EXPECT_EQ(parseScene(document, ".").volume.patientFrame, std::optional<bool>(false));
  document["volume"]["patient_frame"] = "yes";
  EXPECT_THROW(parseScene(document, "."), Error);
  EXPECT_THROW(parseScene({{"volume", {{"generate", "sphere"}, {"patient_frame", true}}}}, "."), Error);
}

// Every embedded preset is a valid transfer function spanning the window, reachable from a
// scene, with a one-line description; the CT presets bring a window in Hounsfield units.
TEST(TransferPresets, EveryEmbeddedPresetIsValid) {
  const std::vector<TransferPreset>& presets = transferPresets();
  for (const char* name : {"ct-bone", "ct-soft-tissue", "ct-lung", "mr-default", "mip-grey", "viridis"}) {
    EXPECT_NE(findTransferPreset(name), nullptr) << name;
  }
  for (std::size_t i = 1; i < presets.size(); ++i)
    EXPECT_LT(presets[i - 1].name, presets[i].name) << "sorted, no duplicates";
  for (const TransferPreset& preset : presets) {
    SCOPED_TRACE(preset.name);
    EXPECT_FALSE(preset.description.empty());
    const auto& points = preset.function.points();
    EXPECT_EQ(points.front().value, 0.0);
    EXPECT_EQ(points.back().value, 1.0);
    EXPECT_GT(preset.function.maxAlpha(0.0, 1.0), 0.0) << "something must show";
    EXPECT_EQ(preset.function.evaluate(0.0).a, 0.0) << "the bottom of the window is clear (background, air)";
    json document = minimal();
    document["transfer_function"] = {{"preset", preset.name}};
    const Scene scene = parseScene(document, ".");
    ASSERT_EQ(scene.transferFunction.points().size(), points.size());
    for (std::size_t p = 0; p < points.size(); ++p) EXPECT_EQ(scene.transferFunction.points()[p].rgba, points[p].rgba);
    EXPECT_EQ(scene.presetWindow, preset.window);
    EXPECT_FALSE(scene.window.has_value()) << "the data decides whether the preset's window applies";
    EXPECT_EQ(preset.window.has_value(), preset.name.starts_with("ct-")) << "HU windows for CT only";
  }
  EXPECT_NE(transferPresetNames().find("ct-bone, "), std::string::npos) << transferPresetNames();
}

// The preset files are the source of truth: what is embedded is what assets/presets holds.
TEST(TransferPresets, EmbeddedPresetsAreTheAssetFiles) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VOLTRA_ASSETS_DIR) + "/presets")) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().stem().string();
    files.insert(name);
    std::ostringstream text;
    text << std::ifstream(entry.path()).rdbuf();
    const TransferPreset fromFile = parseTransferPreset(name, text.str());
    const TransferPreset* embedded = findTransferPreset(name);
    ASSERT_NE(embedded, nullptr) << name << " is not embedded (reconfigure?)";
    EXPECT_EQ(embedded->description, fromFile.description) << name;
    EXPECT_EQ(embedded->window, fromFile.window) << name;
    ASSERT_EQ(embedded->function.points().size(), fromFile.function.points().size()) << name;
    for (std::size_t p = 0; p < fromFile.function.points().size(); ++p) {
      EXPECT_EQ(embedded->function.points()[p].value, fromFile.function.points()[p].value) << name;
      EXPECT_EQ(embedded->function.points()[p].rgba, fromFile.function.points()[p].rgba) << name;
    }
  }
  EXPECT_EQ(files.size(), transferPresets().size());
}

TEST(TransferPresets, PresetAndPointsExcludeEachOther) {
  json both = minimal();
  both["transfer_function"] = {{"preset", "ct-bone"}, {"points", {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}}};
  const std::string error = errorOf(both);
  EXPECT_NE(error.find("transfer_function.preset and transfer_function.points"), std::string::npos) << error;
  json neither = minimal();
  neither["transfer_function"] = json::object();
  EXPECT_NE(errorOf(neither).find("transfer_function.points: missing"), std::string::npos) << errorOf(neither);
  json notAString = minimal();
  notAString["transfer_function"] = {{"preset", 3}};
  EXPECT_NE(errorOf(notAString).find("transfer_function.preset: expected a string"), std::string::npos)
      << errorOf(notAString);
  json extra = minimal();
  extra["transfer_function"] = {{"preset", "ct-bone"}, {"opacity", 2}};
  EXPECT_NE(errorOf(extra).find("transfer_function.opacity: unknown key"), std::string::npos) << errorOf(extra);
}

TEST(TransferPresets, AnUnknownNameListsThePresets) {
  json document = minimal();
  document["transfer_function"] = {{"preset", "ct-bones"}};
  const std::string error = errorOf(document);
  EXPECT_NE(error.find("transfer_function.preset: \"ct-bones\" is not a preset; presets: " + transferPresetNames()),
            std::string::npos)
      << error;
  for (const TransferPreset& preset : transferPresets()) EXPECT_NE(error.find(preset.name), std::string::npos) << error;
}

// A preset's window (Hounsfield units) is the default for CT data in HU; an explicit
// window wins, and other data keeps the data's window.
TEST(TransferPresets, PresetWindowAppliesToCtUnlessTheSceneSetsOne) {
  Volume ct({16, 8, 8}, VoxelType::kInt16);
  for (std::size_t i = 0; i < ct.voxelCount(); ++i) ct.setRawValue(i, double(i % 16) * 150.0 - 1000.0);
  const glm::dvec2 boneWindow = *findTransferPreset("ct-bone")->window;
  json document = {{"volume", {{"file", "ct.nii.gz"}, {"modality", "CT"}}}};
  applyOverride(document, "transfer_function.preset=ct-bone");
  Scene preset = parseScene(document, ".");
  resolveDefaults(preset, ct);
  EXPECT_EQ(preset.window, std::optional(boneWindow));
  // The report's settings keep the expanded points and the window: they render the same.
  const Scene again = parseScene(sceneToJson(preset), "/");
  EXPECT_EQ(again.window, std::optional(boneWindow));
  ASSERT_EQ(again.transferFunction.points().size(), preset.transferFunction.points().size());
  for (std::size_t p = 0; p < again.transferFunction.points().size(); ++p) {
    EXPECT_EQ(again.transferFunction.points()[p].value, preset.transferFunction.points()[p].value);
    EXPECT_EQ(again.transferFunction.points()[p].rgba, preset.transferFunction.points()[p].rgba);
  }
  applyOverride(document, "window=[0.25,0.75]");
  Scene explicitWindow = parseScene(document, ".");
  resolveDefaults(explicitWindow, ct);
  EXPECT_EQ(explicitWindow.window, std::optional(glm::dvec2(0.25, 0.75)));
  // Data that is not CT keeps its own window (a generated volume: its range).
  const Volume volume = generateVolume("ramp", {20, 10, 10});  // values in [0, 1]
  json generated = minimal();
  generated["transfer_function"] = {{"preset", "ct-bone"}};
  Scene data = parseScene(generated, ".");
  resolveDefaults(data, volume);
  ASSERT_TRUE(data.window.has_value());
  EXPECT_NEAR(data.window->x, 0.5 / 20, 1e-6);
  EXPECT_NEAR(data.window->y, 19.5 / 20, 1e-6);
}

// A preset file is checked as strictly as a scene; errors name the preset and the key.
TEST(TransferPresets, PresetFilesAreStrict) {
  auto errorOfPreset = [](const std::string& text) {
    try {
      parseTransferPreset("p", text);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  const std::string points = R"("points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]])";
  EXPECT_EQ(errorOfPreset(R"({"description": "d", )" + points + "}"), "");
  EXPECT_EQ(errorOfPreset(R"({"description": "d", "window": [-5, 5], )" + points + "}"), "");
  EXPECT_NE(errorOfPreset("{" + points + "}").find("preset p: description"), std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "two\nlines", )" + points + "}").find("one line"), std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "d", "colour": 1, )" + points + "}").find("preset p: colour: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "d", "window": [5, 5], )" + points + "}").find("preset p: window"),
            std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "d", "points": [[0, 0, 0, 0]]})").find("preset p: points[0]"),
            std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "d", "points": [[0, 0, 0, 0, 2]]})").find("preset p: points"),
            std::string::npos);
  EXPECT_NE(errorOfPreset(R"({"description": "d"})").find("preset p: points: missing"), std::string::npos);
  EXPECT_NE(errorOfPreset("{").find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace voltra
