#include "study/peers.hpp"

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "study/image_file.hpp"
#include "study/reference.hpp"

namespace voltra::app {
namespace {

std::string where(const std::filesystem::path& file, std::size_t index, const char* key) {
  return concat("peers '", file.string(), "': points[", index, "].", key);
}

}  // namespace

std::vector<PeerPoint> loadPeers(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail("peers '", file.string(), "' does not exist");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(std::ifstream(file));
  } catch (const nlohmann::json::parse_error& error) {
    fail("peers '", file.string(), "' is not valid JSON: ", error.what());
  }
  const nlohmann::json* points = &document;
  if (document.is_object()) {
    if (!document.contains("points")) fail("peers '", file.string(), "': missing \"points\"");
    points = &document["points"];
  }
  if (!points->is_array()) fail("peers '", file.string(), "': \"points\" must be an array");
  std::vector<PeerPoint> peers;
  const auto base = file.parent_path();
  for (std::size_t i = 0; i < points->size(); ++i) {
    const nlohmann::json& p = (*points)[i];
    if (!p.is_object()) fail("peers '", file.string(), "': points[", i, "] must be an object");
    PeerPoint peer;
    if (!p.contains("renderer") || !p["renderer"].is_string()) fail(where(file, i, "renderer"), ": expected a string");
    peer.renderer = p["renderer"].get<std::string>();
    if (p.contains("setting")) {
      if (!p["setting"].is_string()) fail(where(file, i, "setting"), ": expected a string");
      peer.setting = p["setting"].get<std::string>();
    }
    if (!p.contains("ms") || !p["ms"].is_number() || !(p["ms"].get<double>() > 0.0)) {
      fail(where(file, i, "ms"), ": expected a time in milliseconds > 0");
    }
    peer.ms = p["ms"].get<double>();
    if (p.contains("image")) {
      if (!p["image"].is_string()) fail(where(file, i, "image"), ": expected a path");
      const std::filesystem::path image = p["image"].get<std::string>();
      peer.image = image.is_absolute() ? image : base / image;
    }
    if (p.contains("rmse_rgb")) {
      if (!p["rmse_rgb"].is_number() || !(p["rmse_rgb"].get<double>() >= 0.0))
        fail(where(file, i, "rmse_rgb"), ": expected a number >= 0");
      peer.rmseRgb = p["rmse_rgb"].get<double>();
    }
    if (!peer.image && !peer.rmseRgb)
      fail(where(file, i, "image"), ": a point needs an image to measure or a quoted rmse_rgb");
    peer.measured = peer.image.has_value();
    if (p.contains("measured")) {
      if (!p["measured"].is_boolean()) fail(where(file, i, "measured"), ": expected true or false");
      peer.measured = p["measured"].get<bool>();
    }
    if (p.contains("source") && p["source"].is_string()) peer.source = p["source"].get<std::string>();
    for (const auto& [key, value] : p.items()) {
      if (key != "renderer" && key != "setting" && key != "ms" && key != "image" && key != "rmse_rgb" &&
          key != "measured" && key != "source" && key != "max_abs_rgb") {
        peer.extra[key] = value;
      }
    }
    peers.push_back(std::move(peer));
  }
  return peers;
}

void measurePeers(std::vector<PeerPoint>& points, const Reference& reference) {
  for (PeerPoint& point : points) {
    if (!point.image) continue;
    const LoadedImage image = readImage(*point.image);
    if (image.width != reference.width || image.height != reference.height) {
      fail("peer image '", point.image->string(), "' is ", image.width, "x", image.height, "; the study renders ",
           reference.width, "x", reference.height);
    }
    std::vector<float> rgb(std::size_t(image.width) * image.height * 3);
    for (std::size_t p = 0; p < rgb.size() / 3; ++p) {
      for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = image.pixels[p * image.channels + c];
    }
    const ImageError error = compareRgb(rgb, reference.rgba);
    point.rmseRgb = error.rmseRgb;
    point.maxAbs = error.maxAbs;
  }
}

nlohmann::json peersJson(const std::vector<PeerPoint>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const PeerPoint& point : points) {
    nlohmann::json p = point.extra;
    p.update(
        {{"renderer", point.renderer}, {"setting", point.setting}, {"ms", point.ms}, {"measured", point.measured}});
    if (point.rmseRgb) p["rmse_rgb"] = *point.rmseRgb;
    if (point.maxAbs) p["max_abs_rgb"] = *point.maxAbs;
    if (point.image) p["image"] = point.image->string();
    if (!point.source.empty()) p["source"] = point.source;
    out.push_back(p);
  }
  return out;
}

}  // namespace voltra::app
