// Transfer-function presets a scene names ("transfer_function": {"preset": "ct-bone"}):
// the files assets/presets/*.json, embedded at build time, parsed and checked on first use.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "volume/transfer_function.hpp"

namespace voltra {

struct TransferPreset {
  std::string name;         // the file name without ".json"
  std::string description;  // one line
  TransferFunction function{TransferFunction::ramp()};
  // Raw data units (Hounsfield units for the CT presets): the window where the scene sets
  // none. nullopt: the data's default window (scene.hpp, resolveDefaults).
  std::optional<glm::dvec2> window;
};

// Every embedded preset, sorted by name. A broken preset file is an Error naming it.
const std::vector<TransferPreset>& transferPresets();
// nullptr when no preset has this name.
const TransferPreset* findTransferPreset(std::string_view name);
// "ct-bone, ct-lung, ...", for messages.
std::string transferPresetNames();

// One preset file's text: {"description": "...", "points": [[v, r, g, b, a], ...],
// "window": [lo, hi] (optional)}; strict like the scene file. `name` is for messages.
TransferPreset parseTransferPreset(const std::string& name, const std::string& text);

}  // namespace voltra
