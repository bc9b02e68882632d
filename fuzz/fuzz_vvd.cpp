// Voreen .vvd headers (io/vvd_reader.hpp).
#include "fuzz_common.hpp"
#include "io/vvd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::parseVvd(voltra::fuzz::text(data, size), "/fuzz"); });
}
