// `voltra render` with a histogram render mode: the chart written as the image, no GPU.
#pragma once

#include "render_command.hpp"
#include "scene_setup.hpp"

namespace voltra::app {

// `prepared.scene` has a histogram render mode; `startMs` is the command's time so far.
int runHistogramRender(const RenderOptions& options, const PreparedScene& prepared, double startMs);

}  // namespace voltra::app
