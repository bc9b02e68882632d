// Voreen volumes: a .vvd XML header (tinyxml2) naming a raw file, its format and size,
// with Spacing and Offset meta items. Voreen's Offset is the corner of the volume (it is
// centred at 0 for walnut.vvd: offset = -dims * spacing / 2), which is voltra's origin.
// The raw file is read by raw_reader.hpp, little-endian.
#pragma once

#include <filesystem>
#include <string_view>

#include "io/loaded_volume.hpp"
#include "io/raw_reader.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

// Throws an Error without the file name; `folder` resolves the raw file's relative name.
RawVolumeInfo parseVvd(std::string_view text, const std::filesystem::path& folder);

LoadedVolume readVvd(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
