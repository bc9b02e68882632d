// VTK SLC files (io/slc_reader.hpp): the header and, for volumes of at most 2^20 voxels,
// the slices and their run-length decoding.
#include <sstream>

#include "fuzz_common.hpp"
#include "io/slc_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] {
    std::istringstream in{std::string(voltra::fuzz::text(data, size))};
    const voltra::io::SlcHeader header = voltra::io::parseSlcHeader(in);
    const long double voxels = (long double)header.dims[0] * header.dims[1] * header.dims[2];
    if (voxels > (1 << 20)) return;
    voltra::Volume volume({int(header.dims[0]), int(header.dims[1]), int(header.dims[2])}, voltra::VoxelType::kUint8);
    voltra::io::readSlcSlices(in, header, volume);
  });
}
