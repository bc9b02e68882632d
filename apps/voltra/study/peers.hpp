// Other renderers' points for the study's plot, from a JSON file:
//   {"points": [{"renderer": "VTK ...", "setting": "sample distance 0.5", "ms": 51.2,
//                "image": "vtk-gpu-0.5.png"}, ...]}
// A point with "image" (relative to the file) is measured here: its RMSE on RGB is taken
// against the study's own reference, the same way as voltra's. A point with "rmse_rgb"
// and no image is quoted from elsewhere and labelled so ("measured": false unless said).
// Other fields (frame times, conventions, load) are kept and written back to study.json.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/image_error.hpp"

namespace voltra::app {

struct Reference;

struct PeerPoint {
  std::string renderer;
  std::string setting;
  double ms = 0.0;
  std::optional<double> rmseRgb;
  std::optional<double> maxAbs;
  std::optional<std::filesystem::path> image;
  bool measured = false;
  std::string source;                               // where a quoted figure comes from
  nlohmann::json extra = nlohmann::json::object();  // any other fields, carried through to study.json
};

// Throws voltra::Error naming the file and the point for missing or mistyped fields.
std::vector<PeerPoint> loadPeers(const std::filesystem::path& file);
// Fills rmse_rgb and max_abs of the points with an image; the image must have the
// reference's size.
void measurePeers(std::vector<PeerPoint>& points, const Reference& reference);
nlohmann::json peersJson(const std::vector<PeerPoint>& points);

}  // namespace voltra::app
