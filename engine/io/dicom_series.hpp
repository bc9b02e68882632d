// DICOM series: a folder of single-slice files, grouped by GDCM (through ITK's
// GDCMSeriesFileNames), each slice read by GDCMImageIO (which applies Rescale Slope and
// Intercept, so CT values come out in Hounsfield units), sorted by the position of the
// slice along the slice normal. Slices that are not evenly spaced, that disagree in size
// or orientation, or sit at the same position are refused or reported; a folder holding
// several series is refused with their list.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"

namespace voltra::io {

// True when `directory` holds at least one file with the DICOM preamble ("DICM" at 128)
// or a .dcm/.ima name.
bool looksLikeDicomDirectory(const std::filesystem::path& directory);

LoadedVolume readDicomSeries(const std::filesystem::path& directory, const ReadOptions& options);

// Writing a series, for tests and for turning any volume into a slice series: one file per
// z slice of an int16 or uint16 volume (values as they should read back, e.g. HU), with
// the volume's geometry. Stored values are (value - intercept) / slope.
struct DicomSeriesOptions {
  std::string modality = "CT";
  double slope = 1.0;
  double intercept = 0.0;
  std::string seriesUid;               // empty: a new one
  std::vector<std::string> fileNames;  // one per slice (in z order); empty: slice0000.dcm, ...
};
void writeDicomSeries(const Volume& volume, const std::filesystem::path& directory, const DicomSeriesOptions& options);

}  // namespace voltra::io
