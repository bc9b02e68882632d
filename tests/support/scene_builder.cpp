#include "support/scene_builder.hpp"

#include "io/polyline_reader.hpp"
#include "scene/scene_json.hpp"

namespace voltra::test {

TestScene buildScene(const nlohmann::json& document) {
  nlohmann::json merged = nlohmann::json::parse(R"({
    "volume": {"generate": "sphere", "size": [32, 32, 32]},
    "image": {"width": 64, "height": 64, "background": [0, 0, 0, 1]}
  })");
  if (document.contains("volume")) merged.erase("volume");  // a volume replaces the default, never merges
  merged.merge_patch(document);
  Scene scene = parseScene(merged, ".");
  io::loadSceneLines(scene);
  io::LoadedVolume volume = io::loadVolume(scene.volume);
  resolveDefaults(scene, volume.volume);
  return {std::move(scene), std::move(volume)};
}

std::string sharedDataPath(const std::string& relative) { return std::string(VOLTRA_SHARED_DATA_DIR) + "/" + relative; }

}  // namespace voltra::test
