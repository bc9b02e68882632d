// Which reader a path goes to: by what it is (a folder: DICOM series, image stack or
// vtk.js), by its name (.nrrd, .nii.gz, ...), else by its first bytes. Headerless raw is
// chosen by the scene (volume.dims and volume.type) or by a sidecar, never guessed.
#pragma once

#include <filesystem>
#include <string>

namespace voltra::io {

enum class VolumeFormat {
  kRaw,
  kRawSidecar,
  kNrrd,
  kNifti,
  kMetaImage,
  kDicomFile,
  kDicomSeries,
  kTiff,
  kImageStack,
  kVtkLegacy,
  kVti,
  kPvti,
  kSlc,
  kMinc,
  kVtkJs,
  kMgh,
  kVoreen,
  kVdb,
};

std::string volumeFormatName(VolumeFormat format);

// Throws for a path that does not exist, an unrecognised file and a folder voltra cannot
// read, naming the path and what would be accepted. `raw`: the scene made it raw.
VolumeFormat detectVolumeFormat(const std::filesystem::path& path, bool raw);

}  // namespace voltra::io
