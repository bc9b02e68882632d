// Legacy VTK STRUCTURED_POINTS (.vtk), ASCII or big-endian BINARY, read by voltra: header lines
// of whitespace are skipped as VTK skips them (ITK refuses them), and every refusal names the
// line and what was expected. The first SCALARS array is read, else the first point attribute.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"
#include "io/sample_type.hpp"

namespace voltra::io {

struct VtkLegacyHeader {
  bool binary = false;
  std::array<std::int64_t, 3> dims{1, 1, 1};
  glm::dvec3 origin{0.0};  // the position of point 0 (a voxel centre)
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};  // DIRECTION's 9 values, row by row (as in a .vti's Direction)
  std::string attribute;      // "SCALARS", "VECTORS", ...
  std::string arrayName;
  SampleType type = SampleType::kFloat32;
  int components = 1;
  std::uint64_t dataOffset = 0;  // the byte the chosen array's values start at
  int dataLine = 0;              // the header line just before them
};

// Reads the header from `in` (at the file's start) up to the chosen array's values and leaves
// `in` there. Throws an Error "line N: expected ..., got ..." (without the file name).
VtkLegacyHeader parseVtkLegacyHeader(std::istream& in);

// The values of an ASCII file's chosen array, from `in` as parseVtkLegacyHeader left it,
// into `volume` (the header's dims) as samples of `layout`.
void readVtkLegacyAscii(std::istream& in, const VtkLegacyHeader& header, const SampleLayout& layout, Volume& volume);

LoadedVolume readVtkLegacy(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
