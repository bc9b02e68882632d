#include "io/raw_sidecar.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

using nlohmann::json;

class SidecarReader {
 public:
  SidecarReader(const json& object, const std::filesystem::path& file) : object_(object), file_(file) {
    if (!object_.is_object()) fail(where(), "expected a JSON object");
  }
  bool has(const char* key) const { return object_.contains(key); }
  const json& get(const char* key) {
    used_.insert(key);
    return object_.at(key);
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(where(), path, ": expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where(), path, ": must be finite");
    return d;
  }
  glm::dvec3 vector3(const char* key) {
    const json& v = get(key);
    if (!v.is_array() || v.size() != 3) fail(where(), key, ": expected an array of 3 numbers");
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) out[i] = number(v[i], concat(key, "[", i, "]"));
    return out;
  }
  std::int64_t integer(const json& v, const std::string& path, double lo, double hi) const {
    const double d = number(v, path);
    if (d != std::floor(d) || d < lo || d > hi)
      fail(where(), path, ": expected an integer in [", lo, ", ", hi, "], got ", d);
    return std::int64_t(d);
  }
  std::string string(const char* key) {
    const json& v = get(key);
    if (!v.is_string()) fail(where(), key, ": expected a string");
    return v.get<std::string>();
  }
  void finish() const {
    for (const auto& item : object_.items()) {
      if (!used_.count(item.key())) fail(where(), item.key(), ": unknown key");
    }
  }
  std::string where() const { return concat("raw sidecar ", quoted(file_), ": "); }

 private:
  const json& object_;
  std::filesystem::path file_;
  std::set<std::string> used_;
};

}  // namespace

std::optional<std::filesystem::path> findRawSidecar(const std::filesystem::path& raw) {
  std::filesystem::path sidecar = raw;
  sidecar += ".json";
  std::error_code ec;
  if (std::filesystem::is_regular_file(sidecar, ec)) return sidecar;
  return std::nullopt;
}

RawVolumeInfo parseRawSidecar(std::string_view text, const std::filesystem::path& sidecar,
                              const std::filesystem::path& raw) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    fail("raw sidecar ", quoted(sidecar), " is not valid JSON: ", error.what());
  }
  SidecarReader reader(document, sidecar);
  RawVolumeInfo info;
  info.file = raw;
  if (!reader.has("dims")) fail(reader.where(), "dims: missing");
  if (!reader.has("type")) fail(reader.where(), "type: missing");
  const json& dims = reader.get("dims");
  if (!dims.is_array() || dims.size() != 3) fail(reader.where(), "dims: expected an array of 3 integers");
  for (int i = 0; i < 3; ++i) info.dims[i] = reader.integer(dims[i], concat("dims[", i, "]"), 1, 2147483647.0);
  const std::string type = reader.string("type");
  const auto sample = parseSampleType(type);
  if (!sample)
    fail(reader.where(), "type: \"", type,
         "\" is not one of uint8, int8, uint16, int16, uint32, int32, float32, float64");
  info.type = *sample;
  if (reader.has("components")) info.components = int(reader.integer(reader.get("components"), "components", 1, 64));
  if (reader.has("endianness")) {
    const std::string order = reader.string("endianness");
    if (order != "little" && order != "big")
      fail(reader.where(), "endianness: \"", order, "\" is not \"little\" or \"big\"");
    info.bigEndian = order == "big";
  }
  if (reader.has("header_bytes"))
    info.headerBytes = std::uint64_t(reader.integer(reader.get("header_bytes"), "header_bytes", 0, 9007199254740992.0));
  if (reader.has("spacing")) {
    info.spacing = reader.vector3("spacing");
    for (int i = 0; i < 3; ++i) {
      if (!(info.spacing[i] > 0.0)) fail(reader.where(), "spacing[", i, "]: must be > 0");
    }
  }
  if (reader.has("origin")) info.origin = reader.vector3("origin");
  if (reader.has("direction")) {
    const json& d = reader.get("direction");
    if (!d.is_array() || d.size() != 3) fail(reader.where(), "direction: expected 3 columns of 3 numbers");
    for (int c = 0; c < 3; ++c) {
      if (!d[c].is_array() || d[c].size() != 3) fail(reader.where(), "direction[", c, "]: expected 3 numbers");
      for (int r = 0; r < 3; ++r) info.direction[c][r] = reader.number(d[c][r], concat("direction[", c, "][", r, "]"));
    }
    if (std::abs(glm::determinant(info.direction)) < 1e-12)
      fail(reader.where(), "direction: the columns are degenerate");
  }
  if (reader.has("modality")) info.modality = reader.string("modality");
  reader.finish();
  return info;
}

RawVolumeInfo readRawSidecar(const std::filesystem::path& sidecar, const std::filesystem::path& raw) {
  requireFile(sidecar, "raw sidecar");
  if (fileSize(sidecar) > (1u << 20))
    fail("raw sidecar ", quoted(sidecar), " is larger than 1 MiB; is it really a sidecar?");
  std::ifstream in(sidecar, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return parseRawSidecar(text.str(), sidecar, raw);
}

}  // namespace voltra::io
