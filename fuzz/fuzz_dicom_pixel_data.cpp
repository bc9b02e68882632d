// Finding DICOM's Pixel Data element in arbitrary bytes (io/dicom_check.hpp).
#include "fuzz_common.hpp"
#include "io/dicom_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::findDicomPixelData(voltra::fuzz::bytes(data, size), 0); });
}
