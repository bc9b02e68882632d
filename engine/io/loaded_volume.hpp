// What a reader hands back: the volume in voltra's convention (engine/volume/volume.hpp)
// plus what the file said about it, for `voltra info`, the data-driven defaults and reports.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "volume/volume.hpp"

namespace voltra::io {

struct VolumeInfo {
  std::string format;                 // "NRRD", "NIfTI-1", "DICOM series", ... ("generated" for generators)
  std::string fileType;               // the voxel type as stored: "int8", "float64", ... (Volume::type() is in memory)
  int components = 1;                 // samples per voxel in the file
  int component = 0;                  // the one that was read
  std::string modality;               // "CT", "MR", ... when the header says so (or HU-like rescaled data); else empty
  bool patientFrame = false;          // world axes are the patient's LPS axes (a medical header with an orientation)
  std::optional<glm::dvec2> rescale;  // (slope, intercept) applied to the stored values
  std::string rescaleSource;          // the header fields it came from ("Dose Grid Scaling", ...)
  std::size_t files = 1;              // files read: one per slice for a DICOM series or an image stack
  std::vector<std::string> notes;     // geometry or conversion decisions worth telling the user
  double loadMs = 0.0;
  std::size_t peakRssDeltaBytes = 0;  // growth of the process's peak RSS during the load (0: unknown)
};

struct LoadedVolume {
  Volume volume;
  std::size_t nonFiniteVoxels = 0;  // NaN/Inf voxels replaced by the minimum (Volume::sanitizeNonFinite)
  VolumeInfo info;
};

}  // namespace voltra::io
