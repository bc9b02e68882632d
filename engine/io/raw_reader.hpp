// Raw volumes: headerless voxels, x fastest, with dimensions, type, byte order and a
// header to skip given by the scene or a sidecar (raw_sidecar.hpp). Refuses missing,
// unreadable and short files with a message naming the file.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"
#include "io/sample_type.hpp"

namespace voltra::io {

struct RawVolumeInfo {
  std::filesystem::path file;
  std::array<std::int64_t, 3> dims{0, 0, 0};
  SampleType type = SampleType::kUint8;
  int components = 1;
  bool bigEndian = false;
  std::uint64_t headerBytes = 0;
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};  // corner of voxel 0 (voltra's convention)
  glm::dmat3 direction{1.0};
  std::string modality;
};

// Reads the voxels; the caller sanitizes non-finite values.
LoadedVolume readRawVolume(const RawVolumeInfo& info, const ReadOptions& options = {});

}  // namespace voltra::io
