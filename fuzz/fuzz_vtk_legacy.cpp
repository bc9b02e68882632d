// Legacy VTK headers (io/vtk_legacy_reader.hpp) and, for images of at most 2^16 voxels,
// their ASCII values.
#include <sstream>

#include "fuzz_common.hpp"
#include "io/vtk_legacy_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return voltra::fuzz::run([&] {
    std::istringstream in{std::string(voltra::fuzz::text(data, size))};
    const voltra::io::VtkLegacyHeader header = voltra::io::parseVtkLegacyHeader(in);
    const long double voxels = (long double)header.dims[0] * header.dims[1] * header.dims[2];
    if (header.binary || voxels > (1 << 16)) return;
    voltra::Volume volume({int(header.dims[0]), int(header.dims[1]), int(header.dims[2])},
                          voltra::io::storageType(header.type));
    const voltra::io::SampleLayout layout{.type = header.type, .components = header.components};
    voltra::io::readVtkLegacyAscii(in, header, layout, volume);
  });
}
