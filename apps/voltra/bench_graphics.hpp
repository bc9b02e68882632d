// `voltra bench`'s graphics rows: splats (a million points of 4 pixels, each blend), 2048
// illuminated lines of 32 segments, the workload volume drawn as splats, and a 128^3 volume
// raycast, splatted and split in half between the two. Each row's median GPU time per pass.
#pragma once

#include <nlohmann/json.hpp>

#include "gpu/context.hpp"
#include "volume/volume.hpp"

namespace voltra::app {

// `workload`: the raycast rows' scene document, `volume` its volume. Prints a table and
// returns the rows as JSON.
nlohmann::json runGraphicsBench(gpu::Context& context, const nlohmann::json& workload, const Volume& volume, int frames,
                                bool quick);

}  // namespace voltra::app
