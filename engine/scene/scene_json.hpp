// The scene file: JSON in, validated Scene out. Strict: an unknown key or a value of the
// wrong type is an error naming its path ("camera.eye: expected 3 numbers"). Relative
// volume paths resolve against the scene file's folder.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace voltra {

nlohmann::json loadSceneDocument(const std::filesystem::path& file);
// The built-in demo: a generated volume, no dataset needed.
nlohmann::json demoSceneDocument();

// "camera.eye=[1,2,3]", "mode=mip": the value is JSON when it parses as JSON, else a string.
void applyOverride(nlohmann::json& document, const std::string& assignment);
// The command lines' --set: as applyOverride on a scene, but a key of the volume object may
// come without "volume." (component=1 is volume.component=1), so that `voltra info` and
// `voltra render` take the same spellings.
void applySceneOverride(nlohmann::json& document, const std::string& assignment);

Scene parseScene(const nlohmann::json& document, const std::filesystem::path& baseDirectory);

// A transfer function's control points, [[v, r, g, b, a], ...]: the scene's
// transfer_function.points and a preset file's points (scene/presets.hpp). `path` names
// the array in errors.
TransferFunction parseTransferPoints(const nlohmann::json& points, const std::string& path);

// The settings actually used (after defaults), for reports.
nlohmann::json sceneToJson(const Scene& scene);

}  // namespace voltra
