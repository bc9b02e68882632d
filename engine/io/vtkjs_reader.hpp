// vtk.js HttpDataSetReader image data: a folder with index.json (extent, spacing, origin,
// direction, the arrays' types) and each array in data/<id>, raw or gzip (<id>.gz). The
// JSON through nlohmann_json, the array through zlib; the scalars array is the one
// registered with "setScalars", else the first point-data array.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"
#include "io/sample_type.hpp"

namespace voltra::io {

struct VtkJsIndex {
  std::array<std::int64_t, 6> extent{};
  glm::dvec3 origin{0.0};
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};
  SampleType type = SampleType::kUint8;
  int components = 1;
  std::uint64_t size = 0;  // values in the array (voxels x components)
  bool bigEndian = false;
  std::string basepath;
  std::string id;
  std::string name;
};

// Throws an Error without the file name for JSON that is not a vtk.js image.
VtkJsIndex parseVtkJsIndex(std::string_view text);

// `path`: the folder or its index.json.
LoadedVolume readVtkJs(const std::filesystem::path& path, const ReadOptions& options);

}  // namespace voltra::io
