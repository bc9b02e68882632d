// Raw sidecars, `volume.raw.json` (io/raw_sidecar.hpp).
#include "fuzz_common.hpp"
#include "io/raw_sidecar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run(
      [&] { voltra::io::parseRawSidecar(voltra::fuzz::text(data, size), "fuzz.raw.json", "fuzz.raw"); });
}
