#include "io/vtkjs_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/byte_stream.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

using nlohmann::json;

std::optional<SampleType> arrayType(const std::string& name) {
  if (name == "Uint8Array" || name == "Uint8ClampedArray") return SampleType::kUint8;
  if (name == "Int8Array") return SampleType::kInt8;
  if (name == "Uint16Array") return SampleType::kUint16;
  if (name == "Int16Array") return SampleType::kInt16;
  if (name == "Uint32Array") return SampleType::kUint32;
  if (name == "Int32Array") return SampleType::kInt32;
  if (name == "Float32Array") return SampleType::kFloat32;
  if (name == "Float64Array") return SampleType::kFloat64;
  return std::nullopt;
}

std::vector<double> numberArray(const json& object, const char* key, std::size_t count) {
  if (!object.contains(key)) fail(key, ": missing");
  const json& v = object.at(key);
  if (!v.is_array() || v.size() != count) fail(key, ": expected ", count, " numbers");
  std::vector<double> out;
  for (const json& item : v) {
    if (!item.is_number() || !std::isfinite(item.get<double>())) fail(key, ": expected finite numbers");
    out.push_back(item.get<double>());
  }
  return out;
}

std::string stringField(const json& object, const char* key) {
  if (!object.contains(key) || !object.at(key).is_string()) fail(key, ": expected a string");
  return object.at(key).get<std::string>();
}

}  // namespace

VtkJsIndex parseVtkJsIndex(std::string_view text) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    fail("not valid JSON: ", error.what());
  }
  if (!document.is_object()) fail("expected a JSON object");
  if (document.contains("vtkClass") && document["vtkClass"] != "vtkImageData") {
    fail("vtkClass is ", document["vtkClass"].dump(), ", not \"vtkImageData\"");
  }
  VtkJsIndex index;
  const auto extent = numberArray(document, "extent", 6);
  for (int i = 0; i < 6; ++i) {
    if (extent[i] != std::floor(extent[i]) || std::abs(extent[i]) > 2147483647.0) fail("extent: expected integers");
    index.extent[i] = std::int64_t(extent[i]);
  }
  if (document.contains("spacing")) {
    const auto s = numberArray(document, "spacing", 3);
    index.spacing = {s[0], s[1], s[2]};
  }
  if (document.contains("origin")) {
    const auto o = numberArray(document, "origin", 3);
    index.origin = {o[0], o[1], o[2]};
  }
  if (document.contains("direction")) {
    // vtk.js stores the 3x3 direction row by row, each row one index axis in world space.
    const auto m = numberArray(document, "direction", 9);
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) index.direction[c][r] = m[3 * c + r];
    }
  }
  if (!document.contains("pointData") || !document["pointData"].is_object()) fail("pointData: missing");
  const json& arrays = document["pointData"].value("arrays", json::array());
  if (!arrays.is_array() || arrays.empty()) fail("pointData.arrays: no arrays");
  const json* chosen = nullptr;
  for (const json& entry : arrays) {
    if (!entry.is_object() || !entry.contains("data") || !entry["data"].is_object())
      fail("pointData.arrays: expected {\"data\": {...}} entries");
    const json& data = entry["data"];
    const bool scalars =
        data.contains("ref") && data["ref"].is_object() && data["ref"].value("registration", "") == "setScalars";
    if (!chosen || scalars) chosen = &data;
    if (scalars) break;
  }
  const json& data = *chosen;
  const std::string type = stringField(data, "dataType");
  const auto sample = arrayType(type);
  if (!sample) fail("dataType \"", type, "\" is not supported");
  index.type = *sample;
  if (data.contains("numberOfComponents")) {
    const json& n = data["numberOfComponents"];
    if (!n.is_number_integer() || n.get<int64_t>() < 1 || n.get<int64_t>() > 64)
      fail("numberOfComponents: expected 1 to 64");
    index.components = n.get<int>();
  }
  if (!data.contains("size") || !data["size"].is_number_unsigned()) fail("size: expected a non-negative integer");
  index.size = data["size"].get<std::uint64_t>();
  if (!data.contains("ref") || !data["ref"].is_object()) fail("ref: missing (the array is not stored in a file)");
  const json& ref = data["ref"];
  index.id = stringField(ref, "id");
  index.basepath = ref.contains("basepath") ? stringField(ref, "basepath") : "";
  if (ref.contains("encode")) index.bigEndian = stringField(ref, "encode") == "BigEndian";
  if (data.contains("name") && data["name"].is_string()) index.name = data["name"].get<std::string>();
  // The id names a file inside the folder: nothing that climbs out of it.
  for (const std::string* part : {&index.id, &index.basepath}) {
    if (part->find("..") != std::string::npos || (!part->empty() && part->front() == '/'))
      fail("ref: the path \"", *part, "\" leaves the data set's folder");
  }
  return index;
}

LoadedVolume readVtkJs(const std::filesystem::path& path, const ReadOptions& options) {
  std::error_code ec;
  const std::filesystem::path indexFile = std::filesystem::is_directory(path, ec) ? path / "index.json" : path;
  requireFile(indexFile, "vtk.js index");
  const std::string where = concat("vtk.js index ", quoted(indexFile), ": ");
  if (fileSize(indexFile) > (16u << 20)) fail(where, "larger than 16 MiB; not an index");
  std::ifstream in(indexFile, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  VtkJsIndex index;
  try {
    index = parseVtkJsIndex(text.str());
  } catch (const Error& error) {
    fail(where, error.what());
  }
  const std::array<std::int64_t, 3> dims{index.extent[1] - index.extent[0] + 1, index.extent[3] - index.extent[2] + 1,
                                         index.extent[5] - index.extent[4] + 1};
  SampleLayout layout{
      .type = index.type, .components = index.components, .swapBytes = index.bigEndian && sampleSize(index.type) > 1};
  layout.component = pickComponent(indexFile, index.components, options);
  const std::uint64_t needed = checkVolumeSize(indexFile, dims, layout.voxelBytes());
  if (index.size * sampleSize(index.type) != needed) {
    fail(where, "the array has ", index.size, " values, but the extent needs ", needed / sampleSize(index.type));
  }
  const std::filesystem::path folder = indexFile.parent_path() / index.basepath;
  std::filesystem::path data = folder / (index.id + ".gz");
  bool compressed = true;
  if (!std::filesystem::exists(data, ec)) {
    data = folder / index.id;
    compressed = isGzipFile(data);
  }
  requireFile(data, concat("vtk.js array file (of ", quoted(indexFile), ")"));
  const VoxelType target = storageType(index.type);
  Volume volume = allocateVolume(indexFile, dims, target, readVoxelsScratchBytes(layout, target, needed));
  auto stream = openByteStream(data, 0, compressed);
  readVoxels(*stream, layout, volume,
             concat("the index's ", dims[0], "x", dims[1], "x", dims[2], " ", sampleTypeName(index.type)));
  if (stream->finish() > 0) fail("vtk.js array file ", quoted(data), " holds more data than its index says");
  volume.spacing = index.spacing;
  volume.direction = index.direction;
  const glm::dvec3 first(double(index.extent[0]), double(index.extent[2]), double(index.extent[4]));
  volume.origin = index.origin + index.direction * (first * index.spacing) - index.direction * (0.5 * index.spacing);
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = compressed ? "vtk.js image (gzip)" : "vtk.js image";
  loaded.info.fileType = std::string(sampleTypeName(index.type));
  loaded.info.components = index.components;
  loaded.info.component = layout.component;
  if (!index.name.empty()) loaded.info.notes.push_back("array \"" + index.name + "\"");
  return loaded;
}

}  // namespace voltra::io
