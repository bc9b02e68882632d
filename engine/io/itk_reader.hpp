// Formats read through ITK 5's ImageIO classes: NRRD (.nrrd, .nhdr; raw and gzip), MetaImage
// (.mhd, .mha; the header through ITK, the voxels through voltra's checked readers, since
// MetaIO accepts short and corrupt data silently), legacy VTK structured points, TIFF
// (single and multi-page) and single DICOM files, including Enhanced multi-frame ones.
#pragma once

#include <filesystem>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

enum class ItkFormat { kNrrd, kMetaImage, kVtkLegacy, kTiff, kDicomFile };

LoadedVolume readWithItk(const std::filesystem::path& file, ItkFormat format, const ReadOptions& options);

}  // namespace voltra::io
