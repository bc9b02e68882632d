// VTK XML image data (.vti): the XML through tinyxml2, the array through voltra's base64
// and zlib code (ITK reads only legacy VTK). Supported: one piece covering the whole
// extent; point data; inline "binary" (plain or vtkZLibDataCompressor blocks, UInt32 or
// UInt64 headers, either byte order), "ascii", and appended "raw" data. Appended base64
// and the LZ4/LZMA compressors are refused by name.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"
#include "io/sample_type.hpp"

namespace voltra::io {

struct VtiDocument {
  std::array<std::int64_t, 6> extent{};  // x0 x1 y0 y1 z0 z1 (point indices, inclusive)
  glm::dvec3 origin{0.0};
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};
  SampleType type = SampleType::kFloat32;
  int components = 1;
  std::string arrayName;
  std::string format;  // "binary", "ascii" or "appended"
  bool bigEndian = false;
  bool header64 = false;    // header_type="UInt64"
  bool compressed = false;  // vtkZLibDataCompressor
  std::string text;         // inline binary or ascii payload
  std::uint64_t appendedOffset = 0;
  std::string_view appended;  // raw appended bytes (after the '_'), into the caller's buffer

  std::array<std::int64_t, 3> dims() const {
    return {extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1};
  }
};

// Parses the whole file's bytes (appended data stays a view into `file`). Throws an Error
// without the file name.
VtiDocument parseVti(std::string_view file);
// The array's bytes, decoded and decompressed: exactly `expectedBytes` or an Error.
std::vector<std::byte> vtiArrayBytes(const VtiDocument& document, std::uint64_t expectedBytes);

LoadedVolume readVti(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
