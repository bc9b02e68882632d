// Base64 runs as VTK XML writes them (io/base64.hpp).
#include "fuzz_common.hpp"
#include "io/base64.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::decodeBase64(voltra::fuzz::text(data, size)); });
}
