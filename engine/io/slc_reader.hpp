// VTK SLC volumes (.slc, VolVis's format): a text header, an RGB icon and 8-bit slices, raw
// or run-length encoded, read by voltra (no Debian library reads them).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <istream>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

struct SlcHeader {
  std::array<std::int64_t, 3> dims{1, 1, 1};
  glm::dvec3 spacing{1.0};
  int unitType = 0;
  int compression = 0;  // 0: raw slices, 1: run-length encoded
  int iconWidth = 0, iconHeight = 0;
};

// Reads the header and skips the icon, leaving `in` at the first slice. Errors name the field.
SlcHeader parseSlcHeader(std::istream& in);

// Reads every slice into `volume` (uint8, the header's dims) from `in` as parseSlcHeader
// left it; every run is checked against the slice it fills.
void readSlcSlices(std::istream& in, const SlcHeader& header, Volume& volume);

LoadedVolume readSlc(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
