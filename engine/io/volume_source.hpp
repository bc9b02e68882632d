// The scene's volume, loaded or generated: the format detected (volume_format.hpp), the
// scene's geometry overrides applied, the geometry checked, NaN/Inf voxels made safe and
// counted, and the load timed.
#pragma once

#include "io/loaded_volume.hpp"
#include "scene/scene.hpp"

namespace voltra::io {

LoadedVolume loadVolume(const VolumeSource& source);

// After loading: what the scene leaves unset comes from the file's header: the modality
// (a CT gets the CT window) and whether the world is the patient's frame (the default view).
void adoptFileDefaults(VolumeSource& source, const LoadedVolume& loaded);

}  // namespace voltra::io
