// One zlib/gzip block inflated into a fixed size (io/byte_stream.hpp, VTK XML blocks). The
// first byte picks the expected size, so short, exact and long outputs are all tried.
#include <vector>

#include "fuzz_common.hpp"
#include "io/byte_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::vector<std::byte> out(std::size_t(data[0]) * 64);
  return voltra::fuzz::run([&] { voltra::io::inflateExactly(voltra::fuzz::bytes(data + 1, size - 1), out, "fuzz"); });
}
