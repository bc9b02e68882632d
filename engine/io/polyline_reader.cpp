#include "io/polyline_reader.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/geometry_json.hpp"

namespace voltra::io {
namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::vector<Polyline> parsePolylinesJson(const std::string& text, const std::string& name) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);  // its errors name the line and column
  } catch (const nlohmann::json::parse_error& error) {
    fail(name, " is not valid JSON: ", error.what());
  }
  try {
    ObjectReader reader(document, "");
    if (!reader.has("polylines")) fail("polylines: missing");
    std::vector<Polyline> polylines = parsePolylines(reader.raw("polylines"), "polylines");
    reader.finish();
    return polylines;
  } catch (const Error& error) {
    fail(name, ": ", error.what());
  }
}

}  // namespace

std::vector<Polyline> readPolylines(const std::filesystem::path& file) {
  const std::string name = "line file '" + file.string() + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(name, " does not exist or is not a file");
  const std::string extension = lowerExtension(file);
  if (extension != ".json" && extension != ".csv" && extension != ".vtk") {
    fail(name, ": unknown line format '", extension, "' (expected .json, .csv or .vtk)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open ", name);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  if (extension == ".csv") return parsePolylinesCsv(text, name);
  if (extension == ".vtk") return parsePolylinesVtk(text, name);
  return parsePolylinesJson(text, name);
}

void loadSceneLines(Scene& scene) {
  if (scene.lines.file) scene.lines.polylines = readPolylines(*scene.lines.file);
}

}  // namespace voltra::io
