// GDCM reads a DICOM file whose pixel data is cut short without complaint (the missing
// pixels come back as zeros). This finds the Pixel Data element (7FE0,0010) and checks
// that the file holds all the bytes its length field declares. Encapsulated (compressed)
// pixel data has no declared length and is left to GDCM's decoders, which do fail.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

namespace voltra::io {

struct DicomPixelData {
  std::uint64_t offset = 0;             // of the element's value
  std::optional<std::uint64_t> length;  // nothing: undefined length (encapsulated)
};

// The last Pixel Data element in `bytes` (the file's end, where top-level pixel data sits),
// read as explicit VR (OB/OW/OD/OF) or implicit VR little endian; nothing if none.
// `base`: the offset of bytes[0] in the file.
std::optional<DicomPixelData> findDicomPixelData(std::span<const std::byte> bytes, std::uint64_t base);

// Throws, naming the file, when its pixel data is shorter than declared.
void checkDicomPixelData(const std::filesystem::path& file);

}  // namespace voltra::io
