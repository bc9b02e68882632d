// The scene's volume, loaded or generated, with non-finite voxels made safe.
#pragma once

#include "io/raw_reader.hpp"
#include "scene/scene.hpp"

namespace voltra::io {

LoadedVolume loadVolume(const VolumeSource& source);

}  // namespace voltra::io
