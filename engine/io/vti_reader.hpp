// VTK XML image data (.vti, and .pvti with a .vti per piece) read by voltra (tinyxml2, base64,
// zlib): pieces covering the whole extent, point data, inline binary (zlib blocks or plain),
// ascii and appended raw data; appended base64 and the LZ4/LZMA compressors are refused.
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

// One Piece: its extent (inside the whole) and where its array's bytes are.
struct VtiPiece {
  std::array<std::int64_t, 6> extent{};
  std::string format;  // "binary", "ascii" or "appended"
  std::string text;    // inline binary or ascii payload
  std::uint64_t appendedOffset = 0;

  std::array<std::int64_t, 3> dims() const {
    return {extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1};
  }
};

struct VtiDocument {
  std::array<std::int64_t, 6> extent{};  // x0 x1 y0 y1 z0 z1 (point indices, inclusive)
  glm::dvec3 origin{0.0};
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};
  SampleType type = SampleType::kFloat32;  // the same array in every piece
  int components = 1;
  std::string arrayName;
  bool bigEndian = false;
  bool header64 = false;      // header_type="UInt64"
  bool compressed = false;    // vtkZLibDataCompressor
  std::string_view appended;  // raw appended bytes (after the '_'), into the caller's buffer
  std::vector<VtiPiece> pieces;

  std::array<std::int64_t, 3> dims() const {
    return {extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1};
  }
};

// A .pvti: the whole image's geometry and the .vti files of its pieces (relative paths).
struct PvtiDocument {
  std::array<std::int64_t, 6> extent{};
  glm::dvec3 origin{0.0};
  glm::dvec3 spacing{1.0};
  glm::dmat3 direction{1.0};
  std::vector<std::string> sources;
};

// Parses the whole file's bytes (appended data stays a view into `file`). Throws an Error
// without the file name.
VtiDocument parseVti(std::string_view file);
PvtiDocument parsePvti(std::string_view file);
// A piece's array bytes, decoded and decompressed: exactly `expectedBytes` or an Error.
std::vector<std::byte> vtiArrayBytes(const VtiDocument& document, const VtiPiece& piece, std::uint64_t expectedBytes);
// The same for a document of one piece.
std::vector<std::byte> vtiArrayBytes(const VtiDocument& document, std::uint64_t expectedBytes);

LoadedVolume readVti(const std::filesystem::path& file, const ReadOptions& options);
// A .pvti and its piece files, assembled into one volume.
LoadedVolume readPvti(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
