// The scene keys of the graphics side: render_mode, hybrid, splats, lines and compositing,
// parsed from (and written back to) a scene's JSON. A line file is only named here;
// io/polyline_reader.hpp reads it.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace voltra {

// Reads the keys from `root` into `scene`; relative line files resolve against `baseDirectory`.
void parseGeometry(ObjectReader& root, Scene& scene, const std::filesystem::path& baseDirectory);

// Polylines from JSON [{"points": [[x, y, z], ...], "color": [r, g, b, a]}, ...]; errors
// name `path` and the polyline at fault.
std::vector<Polyline> parsePolylines(const nlohmann::json& lines, const std::string& path);

// The keys as the report's settings hold them (inline polylines inline, a file by its path).
void writeGeometry(const Scene& scene, nlohmann::json& out);

}  // namespace voltra
