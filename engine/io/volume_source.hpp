// The scene's volume, loaded or generated: the format detected (volume_format.hpp), the
// scene's geometry overrides applied, the geometry checked, NaN/Inf voxels made safe and
// counted, and the load timed.
#pragma once

#include "io/loaded_volume.hpp"
#include "scene/scene.hpp"

namespace voltra::io {

LoadedVolume loadVolume(const VolumeSource& source);

// After loading: a scene that names no modality takes the file's (for the CT window).
void adoptFileModality(VolumeSource& source, const LoadedVolume& loaded);

}  // namespace voltra::io
