// FreeSurfer MGH headers (io/mgh_reader.hpp).
#include "fuzz_common.hpp"
#include "io/mgh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::parseMghHeader(voltra::fuzz::bytes(data, size)); });
}
