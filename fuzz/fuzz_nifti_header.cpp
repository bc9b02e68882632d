// NIfTI-1 and NIfTI-2 headers, their sample type, geometry and scaling (io/nifti_header.hpp).
#include "fuzz_common.hpp"
#include "io/nifti_header.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] {
    const voltra::io::NiftiHeader header = voltra::io::parseNiftiHeader(voltra::fuzz::bytes(data, size));
    voltra::io::niftiGeometry(header);
    voltra::io::niftiRescale(header);
    voltra::io::niftiSample(header);
  });
}
