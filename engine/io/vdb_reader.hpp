// OpenVDB float grids (.vdb, through libopenvdb): the active voxels' bounding box becomes a
// sparse float32 volume (Volume::sparse): 8^3 blocks holding active voxels are stored,
// active tiles and inactive space are constant blocks, so memory follows the active data,
// not the box. Inactive voxels hold the grid's background, which for density grids is 0,
// so they stay empty under the usual transfer functions, and bricking leaves their
// bricks out of the atlas. Double grids are converted to float32 (docs/io.md).
#pragma once

#include <filesystem>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

// With several scalar grids, volume.component picks one (in file order); otherwise the
// grid named "density" is read, and without one the choice is an error listing them.
LoadedVolume readVdb(const std::filesystem::path& file, const ReadOptions& options);

// Writes a float32 volume, dense or sparse, as one sparse float grid named "density"
// (voxels equal to `background` stay inactive), with the volume's geometry. For tests and
// conversions.
void writeVdb(const Volume& volume, const std::filesystem::path& file, float background = 0.0f);

}  // namespace voltra::io
