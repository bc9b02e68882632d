// Image stacks: a folder of 2-D images (TIFF, PNG, ...), one slice each, read through
// OpenImageIO and stacked in the natural order of the numbers in their names (slice2
// before slice10). Images carry no slice spacing: volume.spacing gives it (default 1).
#pragma once

#include <filesystem>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

bool looksLikeImageStack(const std::filesystem::path& directory);
LoadedVolume readImageStack(const std::filesystem::path& directory, const ReadOptions& options);

}  // namespace voltra::io
