#include "scene_setup.hpp"

#include "core/stopwatch.hpp"
#include "scene/scene_json.hpp"

namespace voltra::app {

PreparedScene prepareScene(const std::optional<std::string>& sceneFile, const std::vector<std::string>& overrides) {
  nlohmann::json document = sceneFile ? loadSceneDocument(*sceneFile) : demoSceneDocument();
  for (const auto& assignment : overrides) applyOverride(document, assignment);
  const std::filesystem::path base = sceneFile ? std::filesystem::path(*sceneFile).parent_path() : std::filesystem::path(".");
  Scene scene = parseScene(document, base);
  Stopwatch load;
  io::LoadedVolume volume = io::loadVolume(scene.volume);
  const double loadMs = load.elapsedMs();
  io::adoptFileModality(scene.volume, volume);  // a CT header selects the CT window
  resolveDefaults(scene, volume.volume);
  return {std::move(scene), std::move(volume), loadMs};
}

}  // namespace voltra::app
