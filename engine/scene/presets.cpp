#include "scene/presets.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/embedded_presets.h"
#include "scene/scene_json.hpp"

namespace voltra {

TransferPreset parseTransferPreset(const std::string& name, const std::string& text) {
  using nlohmann::json;
  const std::string where = "preset " + name;
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& error) {
    fail(where, ": not valid JSON: ", error.what());
  }
  if (!document.is_object()) fail(where, ": expected an object");
  for (const auto& [key, value] : document.items()) {
    if (key != "description" && key != "points" && key != "window") fail(where, ": ", key, ": unknown key");
  }
  TransferPreset preset;
  preset.name = name;
  if (!document.contains("description") || !document["description"].is_string()) {
    fail(where, ": description: expected a string");
  }
  preset.description = document["description"].get<std::string>();
  // `voltra presets` prints one line per preset.
  if (preset.description.empty() || preset.description.find('\n') != std::string::npos) {
    fail(where, ": description: must be one line");
  }
  if (!document.contains("points")) fail(where, ": points: missing");
  preset.function = parseTransferPoints(document["points"], where + ": points");
  if (document.contains("window")) {
    const json& window = document["window"];
    if (!window.is_array() || window.size() != 2 || !window[0].is_number() || !window[1].is_number()) {
      fail(where, ": window: expected [lo, hi]");
    }
    const glm::dvec2 range(window[0].get<double>(), window[1].get<double>());
    if (!std::isfinite(range.x) || !std::isfinite(range.y) || !(range.x < range.y)) {
      fail(where, ": window: needs finite lo < hi");
    }
    preset.window = range;
  }
  return preset;
}

const std::vector<TransferPreset>& transferPresets() {
  static const std::vector<TransferPreset> presets = [] {
    std::vector<TransferPreset> all;
    for (const embedded::TextFile& file : embedded::kPresetFiles)
      all.push_back(parseTransferPreset(file.name, file.text));
    std::sort(all.begin(), all.end(), [](const TransferPreset& a, const TransferPreset& b) { return a.name < b.name; });
    return all;
  }();
  return presets;
}

const TransferPreset* findTransferPreset(std::string_view name) {
  for (const TransferPreset& preset : transferPresets()) {
    if (preset.name == name) return &preset;
  }
  return nullptr;
}

std::string transferPresetNames() {
  std::string names;
  for (const TransferPreset& preset : transferPresets()) names += (names.empty() ? "" : ", ") + preset.name;
  return names;
}

}  // namespace voltra
