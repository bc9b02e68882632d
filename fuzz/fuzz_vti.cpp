// VTK XML image data: the document and, for arrays of at most 1 MiB, their decoding
// (base64, block headers, zlib blocks, ascii numbers) (io/vti_reader.hpp).
#include "fuzz_common.hpp"
#include "io/vti_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] {
    const voltra::io::VtiDocument document = voltra::io::parseVti(voltra::fuzz::text(data, size));
    const auto dims = document.dims();
    long double bytes = voltra::io::sampleSize(document.type) * (long double)document.components;
    for (const auto d : dims) bytes *= d > 0 ? (long double)d : 0.0L;
    if (bytes > 0 && bytes <= (1 << 20)) voltra::io::vtiArrayBytes(document, std::uint64_t(bytes));
  });
}
