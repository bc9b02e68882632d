// A second look at gzip-encoded NRRD data before ITK (teem) reads it: teem does not check
// the gzip checksum, so flipped bytes could come back as voxels. This scans the header
// just far enough to find the compressed stream (voltra parses nothing else of NRRD).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace voltra::io {

struct NrrdStreamLocation {
  bool gzip = false;
  std::string dataFile;      // empty: the data follows the header in the same file
  std::uint64_t offset = 0;  // of the stream in its file (attached: the header's length)
  bool checkable = true;     // false for data file lists, patterns and skips (left to teem)
};

// Parses the header at the start of `head` (the file's first bytes). Throws only for a
// header that does not start with "NRRD".
NrrdStreamLocation parseNrrdStreamLocation(std::string_view head);

// For gzip encodings: inflates the whole stream, verifying its checksum, and refuses data
// shorter than `neededBytes`. Other encodings are left to teem, which checks their size.
void checkNrrdCompressedData(const std::filesystem::path& header, std::uint64_t neededBytes);

}  // namespace voltra::io
