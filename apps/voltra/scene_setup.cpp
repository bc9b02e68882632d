#include "scene_setup.hpp"

#include <algorithm>
#include <cctype>

#include "core/stopwatch.hpp"
#include "io/polyline_reader.hpp"
#include "scene/scene_json.hpp"

namespace voltra::app {

namespace {

// `voltra render scan.nii.gz`: a folder, or a file not named *.json (vtk.js's index.json
// excepted), is a volume, rendered by the scene that names only it.
bool namesVolume(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) || name == "index.json" || !name.ends_with(".json");
}

}  // namespace

PreparedScene prepareScene(const std::optional<std::string>& sceneFile, const std::vector<std::string>& overrides) {
  nlohmann::json document;
  if (!sceneFile) {
    document = demoSceneDocument();
  } else if (namesVolume(*sceneFile)) {
    document = {{"volume", {{"file", std::filesystem::absolute(*sceneFile).string()}}}};
  } else {
    document = loadSceneDocument(*sceneFile);
  }
  for (const auto& assignment : overrides) applySceneOverride(document, assignment);
  const std::filesystem::path base =
      sceneFile ? std::filesystem::path(*sceneFile).parent_path() : std::filesystem::path(".");
  Scene scene = parseScene(document, base);
  io::loadSceneLines(scene);
  Stopwatch load;
  io::LoadedVolume volume = io::loadVolume(scene.volume);
  const double loadMs = load.elapsedMs();
  io::adoptFileDefaults(scene.volume, volume);  // a CT header selects the CT window, LPS the front view
  resolveDefaults(scene, volume.volume);
  return {std::move(document), std::move(scene), std::move(volume), loadMs};
}

}  // namespace voltra::app
