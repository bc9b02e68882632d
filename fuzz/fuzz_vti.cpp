// VTK XML image data: the document (.vti, and .pvti's piece list) and, for pieces of at most
// 1 MiB, their arrays' decoding (base64, block headers, zlib blocks, ascii numbers)
// (io/vti_reader.hpp).
#include "fuzz_common.hpp"
#include "io/vti_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  voltra::fuzz::run([&] { voltra::io::parsePvti(voltra::fuzz::text(data, size)); });
  return voltra::fuzz::run([&] {
    const voltra::io::VtiDocument document = voltra::io::parseVti(voltra::fuzz::text(data, size));
    for (const voltra::io::VtiPiece& piece : document.pieces) {
      long double bytes = voltra::io::sampleSize(document.type) * (long double)document.components;
      for (const auto d : piece.dims()) bytes *= d > 0 ? (long double)d : 0.0L;
      if (bytes > 0 && bytes <= (1 << 20)) voltra::io::vtiArrayBytes(document, piece, std::uint64_t(bytes));
    }
  });
}
