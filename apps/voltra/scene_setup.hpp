// Turning command-line input into a ready scene: the document (file or built-in demo)
// with --set overrides, validated, its volume loaded and its defaults resolved.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/volume_source.hpp"
#include "scene/scene.hpp"

namespace voltra::app {

struct PreparedScene {
  nlohmann::json document;  // the scene as JSON, overrides applied (what `scene` was parsed from)
  Scene scene;
  io::LoadedVolume volume;
  double loadMs = 0.0;
};

PreparedScene prepareScene(const std::optional<std::string>& sceneFile, const std::vector<std::string>& overrides);

}  // namespace voltra::app
