#include "io/vvd_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

using tinyxml2::XMLElement;

std::optional<SampleType> voreenFormat(std::string_view name) {
  if (name == "uint8") return SampleType::kUint8;
  if (name == "int8") return SampleType::kInt8;
  if (name == "uint16") return SampleType::kUint16;
  if (name == "int16") return SampleType::kInt16;
  if (name == "uint32") return SampleType::kUint32;
  if (name == "int32") return SampleType::kInt32;
  if (name == "float") return SampleType::kFloat32;
  if (name == "double") return SampleType::kFloat64;
  return std::nullopt;
}

glm::dvec3 vec3Value(const XMLElement* item, const char* what) {
  const XMLElement* value = item->FirstChildElement("value");
  if (!value) fail(what, ": no <value> element");
  glm::dvec3 v;
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (value->QueryDoubleAttribute(names[i], &v[i]) != tinyxml2::XML_SUCCESS || !std::isfinite(v[i])) {
      fail(what, ": attribute ", names[i], " is missing or not a number");
    }
  }
  return v;
}

}  // namespace

RawVolumeInfo parseVvd(std::string_view text, const std::filesystem::path& folder) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    fail("not valid XML: ", document.ErrorStr() ? document.ErrorStr() : "parse error");
  }
  const XMLElement* root = document.FirstChildElement("VoreenData");
  if (!root) fail("no VoreenData element");
  const XMLElement* volumes = root->FirstChildElement("Volumes");
  const XMLElement* volume = volumes ? volumes->FirstChildElement("Volume") : nullptr;
  if (!volume) fail("no Volumes/Volume element");
  if (volume->NextSiblingElement("Volume")) fail("several volumes in one .vvd are not supported");
  const XMLElement* raw = volume->FirstChildElement("RawData");
  if (!raw) fail("no RawData element");
  RawVolumeInfo info;
  const char* filename = raw->Attribute("filename");
  if (!filename || !*filename) fail("RawData has no filename");
  info.file = std::filesystem::path(filename).is_absolute() ? std::filesystem::path(filename) : folder / filename;
  const char* format = raw->Attribute("format");
  const auto type = voreenFormat(format ? format : "");
  if (!type) fail("RawData format \"", format ? format : "", "\" is not supported (uint8..int32, float, double are)");
  info.type = *type;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    int64_t n = 0;
    if (raw->QueryInt64Attribute(axes[i], &n) != tinyxml2::XML_SUCCESS)
      fail("RawData ", axes[i], " is missing or not an integer");
    info.dims[i] = n;
  }
  if (const XMLElement* meta = volume->FirstChildElement("MetaData")) {
    for (const XMLElement* item = meta->FirstChildElement("MetaItem"); item;
         item = item->NextSiblingElement("MetaItem")) {
      const char* name = item->Attribute("name");
      if (!name) continue;
      if (std::string_view(name) == "Spacing") info.spacing = vec3Value(item, "Spacing");
      if (std::string_view(name) == "Offset") info.origin = vec3Value(item, "Offset");
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!(info.spacing[i] > 0.0)) fail("Spacing ", axes[i], " must be > 0");
  }
  return info;
}

LoadedVolume readVvd(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  if (fileSize(file) > (64u << 20)) fail("Voreen header ", quoted(file), " is larger than 64 MiB; not a header");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  RawVolumeInfo info;
  try {
    info = parseVvd(text.str(), file.parent_path());
  } catch (const Error& error) {
    fail("Voreen header ", quoted(file), ": ", error.what());
  }
  LoadedVolume loaded = readRawVolume(info, options);
  loaded.info.format = "Voreen (.vvd + raw)";
  return loaded;
}

}  // namespace voltra::io
