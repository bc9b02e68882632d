#include "io/volume_source.hpp"

#include "volume/generate.hpp"

namespace voltra::io {

LoadedVolume loadVolume(const VolumeSource& source) {
  if (source.isGenerated()) {
    LoadedVolume loaded{generateVolume(source.generator, source.dims, source.value, source.type), 0};
    loaded.volume.spacing = source.spacing;
    loaded.volume.origin = source.origin;
    loaded.nonFiniteVoxels = loaded.volume.sanitizeNonFinite();
    return loaded;
  }
  return readRawVolume({.file = source.file, .dims = source.dims, .type = source.type, .spacing = source.spacing,
                        .origin = source.origin});
}

}  // namespace voltra::io
