// Raw volumes: headerless voxels, x fastest, little-endian, with dimensions and type
// given by the scene. Refuses missing, unreadable and short files with a message naming
// the file; float NaN and Inf voxels are counted, replaced (Volume::sanitizeNonFinite)
// and reported.
#pragma once

#include <filesystem>

#include <glm/glm.hpp>

#include "volume/volume.hpp"

namespace voltra::io {

struct RawVolumeInfo {
  std::filesystem::path file;
  glm::ivec3 dims{0};
  VoxelType type = VoxelType::kUint8;
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
};

struct LoadedVolume {
  Volume volume;
  std::size_t nonFiniteVoxels = 0;
};

LoadedVolume readRawVolume(const RawVolumeInfo& info);

}  // namespace voltra::io
