// vtk.js index.json (io/vtkjs_reader.hpp).
#include "fuzz_common.hpp"
#include "io/vtkjs_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] { voltra::io::parseVtkJsIndex(voltra::fuzz::text(data, size)); });
}
