// NIfTI-1 and NIfTI-2 volumes (.nii, .nii.gz, .hdr + .img): header by nifti_header.hpp,
// voxels straight into the volume through zlib. 4-D and 5-D files hold one volume per
// frame; volume.component picks one.
#pragma once

#include <filesystem>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

LoadedVolume readNifti(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
