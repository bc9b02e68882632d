// FreeSurfer MGH volumes (.mgh, and .mgz = gzip): a 284-byte big-endian header, then the
// voxels (big-endian, x fastest, frames last). voltra reads it itself: ITK has no MGH
// reader. Geometry: vox2ras = Mdc * diag(spacing), centred on c_ras (FreeSurfer's
// conformed default when goodRASFlag is 0), converted to LPS like every other format.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>

#include <glm/glm.hpp>

#include "io/loaded_volume.hpp"
#include "io/read_options.hpp"
#include "io/sample_type.hpp"

namespace voltra::io {

constexpr std::size_t kMghHeaderBytes = 284;

struct MghHeader {
  std::array<std::int64_t, 3> dims{};
  std::int64_t frames = 1;
  SampleType type = SampleType::kUint8;
  bool goodRas = false;
  glm::dvec3 spacing{1.0};
  glm::dmat3 mdc{1.0};  // columns: RAS directions of the index axes
  glm::dvec3 centreRas{0.0};
};

// Throws an Error without the file name for a header that is not MGH.
MghHeader parseMghHeader(std::span<const std::byte> bytes);

LoadedVolume readMgh(const std::filesystem::path& file, const ReadOptions& options);

}  // namespace voltra::io
