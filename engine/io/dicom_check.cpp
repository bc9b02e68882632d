#include "io/dicom_check.hpp"

#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {

std::optional<DicomPixelData> findDicomPixelData(std::span<const std::byte> bytes, std::uint64_t base) {
  const unsigned char tag[4] = {0xe0, 0x7f, 0x10, 0x00};  // (7FE0,0010), little endian
  std::optional<DicomPixelData> found;
  for (std::size_t i = 0; i + 8 <= bytes.size(); ++i) {
    if (std::memcmp(bytes.data() + i, tag, 4) != 0) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + i + 4);
    const bool explicitVr =
        (p[0] == 'O' && (p[1] == 'B' || p[1] == 'W' || p[1] == 'D' || p[1] == 'F')) && p[2] == 0 && p[3] == 0;
    std::uint32_t length = 0;
    DicomPixelData element;
    if (explicitVr) {
      if (i + 12 > bytes.size()) continue;
      std::memcpy(&length, bytes.data() + i + 8, 4);
      element.offset = base + i + 12;
    } else {
      std::memcpy(&length, bytes.data() + i + 4, 4);
      element.offset = base + i + 8;
    }
    if (length != 0xffffffffu) element.length = length;
    found = element;
  }
  return found;
}

void checkDicomPixelData(const std::filesystem::path& file) {
  const std::uintmax_t size = fileSize(file);
  // The element header comes before the pixels, which fill the rest of the file: scanning
  // the first 64 MiB finds it for any image whose pixels start there.
  std::ifstream in(file, std::ios::binary);
  std::vector<std::byte> bytes(std::size_t(std::min<std::uintmax_t>(size, 64u << 20)));
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  bytes.resize(std::size_t(in.gcount()));
  const auto element = findDicomPixelData(bytes, 0);
  if (!element || !element->length) return;
  if (element->offset + *element->length > size) {
    fail("DICOM file ", quoted(file), " is truncated: its pixel data declares ", *element->length, " bytes, but only ",
         size > element->offset ? size - element->offset : 0, " follow");
  }
}

}  // namespace voltra::io
