// The pixels of uncompressed grey DICOM files, read by voltra frame by frame into the volume with
// each frame's own rescale (Enhanced files' per-frame transformation, RT Dose's Dose Grid Scaling):
// ITK applies one rescale to all and holds copies. GDCM parses the header only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/sample_type.hpp"
#include "volume/volume.hpp"

namespace voltra::io {

struct DicomFrameLayout {
  SampleType stored = SampleType::kUint16;
  int bitsStored = 16;
  int columns = 0, rows = 0, frames = 1;
  std::uint64_t pixelOffset = 0;    // the first pixel's byte in the file
  std::vector<glm::dvec2> rescale;  // per frame: (slope, intercept)
  std::string rescaleSource;        // which tags gave it; empty when there is none
  std::string sopClass, modality;

  bool identity() const;
  bool uniform() const;       // every frame has the first frame's rescale
  VoxelType storage() const;  // integer where the rescaled range of Bits Stored fits one
};

// The layout, or nothing when the file is not one voltra reads itself (compressed, colour,
// big endian, a pixel type outside 8/16/32 bits). Throws for a truncated pixel data element.
std::optional<DicomFrameLayout> dicomFrameLayout(const std::filesystem::path& file);

// Reads every frame into `volume` (columns x rows x frames of layout.storage()).
void readDicomFrames(const std::filesystem::path& file, const DicomFrameLayout& layout, Volume& volume);

}  // namespace voltra::io
