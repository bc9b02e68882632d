// Formats read through ITK 5's ImageIO classes: NRRD, MetaImage (voxels through voltra's checked
// readers: MetaIO accepts short data silently), TIFF, MINC and single DICOM files (the pixels of
// uncompressed grey ones through dicom_frames.hpp).
#pragma once

#include <filesystem>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

enum class ItkFormat { kNrrd, kMetaImage, kTiff, kDicomFile, kMinc };

LoadedVolume readWithItk(const std::filesystem::path& file, ItkFormat format, const ReadOptions& options);

}  // namespace voltra::io
