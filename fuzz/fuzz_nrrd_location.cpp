// The NRRD header scan that finds a gzip stream (io/nrrd_check.hpp).
#include "fuzz_common.hpp"
#include "io/nrrd_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::parseNrrdStreamLocation(voltra::fuzz::text(data, size)); });
}
