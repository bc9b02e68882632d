// The scene key `animation` (docs/transitions.md), parsed from and written back to a scene's
// JSON; errors name the key at fault.
#pragma once

#include <nlohmann/json.hpp>

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace voltra {

// Reads `animation` from `root` into `scene` (after the keys it depends on: mode, classification).
void parseAnimation(ObjectReader& root, Scene& scene);

void writeAnimation(const Scene& scene, nlohmann::json& out);

}  // namespace voltra
