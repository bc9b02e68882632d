// The scene keys of the graphics side: render_mode, hybrid, splats, lines and compositing,
// parsed from (and written back to) a scene's JSON. A polyline file is JSON of the form
// {"polylines": [{"points": [[x, y, z], ...], "color": [r, g, b, a]}, ...]}, world coordinates.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace voltra {

// Reads the keys from `root` into `scene`; relative line files resolve against `baseDirectory`.
void parseGeometry(ObjectReader& root, Scene& scene, const std::filesystem::path& baseDirectory);

// Polylines from a file; an error names the file and the line or the polyline at fault.
std::vector<Polyline> loadPolylines(const std::filesystem::path& file);

// The keys as the report's settings hold them (the lines inline).
void writeGeometry(const Scene& scene, nlohmann::json& out);

}  // namespace voltra
