#include "presets_command.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/presets.hpp"

namespace voltra::app {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

std::string windowText(const TransferPreset& preset) {
  return preset.window ? "[" + number(preset.window->x) + ", " + number(preset.window->y) + "]" : "from the data";
}

}  // namespace

void addPresetsCommand(CLI::App& app, PresetsOptions& options) {
  CLI::App* presets = app.add_subcommand("presets", "list the transfer-function presets (transfer_function.preset)");
  presets->add_flag("--json", options.json, "print JSON (with each preset's points) instead of text");
}

int runPresets(const PresetsOptions& options) {
  const std::vector<TransferPreset>& presets = transferPresets();
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const TransferPreset& preset : presets) {
      nlohmann::json points = nlohmann::json::array();
      for (const ControlPoint& p : preset.function.points())
        points.push_back({p.value, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
      out.push_back(
          {{"name", preset.name},
           {"description", preset.description},
           {"window", preset.window ? nlohmann::json{preset.window->x, preset.window->y} : nlohmann::json(nullptr)},
           {"points", points}});
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::size_t nameWidth = 4, windowWidth = 6;
  for (const TransferPreset& preset : presets) {
    nameWidth = std::max(nameWidth, preset.name.size());
    windowWidth = std::max(windowWidth, windowText(preset).size());
  }
  std::printf("%-*s  %-*s  %s\n", int(nameWidth), "name", int(windowWidth), "window", "description");
  for (const TransferPreset& preset : presets) {
    std::printf("%-*s  %-*s  %s\n", int(nameWidth), preset.name.c_str(), int(windowWidth), windowText(preset).c_str(),
                preset.description.c_str());
  }
  std::printf(
      "\nA scene names one as \"transfer_function\": {\"preset\": NAME} (or --set transfer_function.preset=NAME).\n"
      "The window is in raw data units (HU for CT) and applies where the scene sets no \"window\".\n");
  return 0;
}

}  // namespace voltra::app
