// Multi-frame DICOM files for the tests, written element by element with GDCM: Enhanced MR
// (geometry and rescale in the functional groups, a rescale per frame) and RT Dose (Grid
// Frame Offset Vector, Dose Grid Scaling). ../shared/data has neither kind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::test {

struct MultiFrameDicom {
  int columns = 0, rows = 0, frames = 0;
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = false;
  std::vector<std::uint8_t> pixels;  // little endian, frame after frame
  glm::dvec2 pixelSpacing{1.0};      // (x, y): along a row, along a column
  double frameSpacing = 1.0;
  glm::dvec3 firstPosition{0.0};         // centre of the first pixel of frame 0
  std::vector<glm::dvec2> frameRescale;  // Enhanced MR: (slope, intercept) per frame
  double doseGridScaling = 0.0;          // > 0: an RT Dose instead
};

void writeMultiFrameDicom(const std::filesystem::path& file, const MultiFrameDicom& d);
// `from` re-encoded as RLE Lossless (GDCM's codec) into `to`: pixels that only a library decodes.
void compressDicomRle(const std::filesystem::path& from, const std::filesystem::path& to);

// Samples as the little-endian bytes of `pixels`.
template <typename T>
std::vector<std::uint8_t> pixelBytes(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t b = 0; b < sizeof(T); ++b)
      bytes[i * sizeof(T) + b] = std::uint8_t(std::uint64_t(values[i]) >> (8 * b));
  }
  return bytes;
}

}  // namespace voltra::test
