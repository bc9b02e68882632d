// Polylines for the line pass, in world coordinates, from the file a scene's `lines.file`
// names: JSON ({"polylines": [...]}, as inline in a scene), CSV (rows `line_id,x,y,z`) or
// legacy VTK POLYDATA (POINTS and LINES, ASCII or BINARY, file versions up to 5.1). Errors
// name the file and the line at fault.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"

namespace voltra::io {

std::vector<Polyline> readPolylines(const std::filesystem::path& file);

// The text parsers behind it; `name` prefixes their errors.
std::vector<Polyline> parsePolylinesCsv(std::string_view text, const std::string& name);
std::vector<Polyline> parsePolylinesVtk(std::string_view text, const std::string& name);

// Reads scene.lines.file, where set, into scene.lines.polylines.
void loadSceneLines(Scene& scene);

}  // namespace voltra::io
