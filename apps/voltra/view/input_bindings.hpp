// Mouse and keys to camera moves: left drag orbits, right drag (or shift + left) pans,
// middle drag and the wheel zoom; arrows orbit by 5 degrees (with shift: pan), + and -
// zoom, R resets, 1 to 6 are the views from +x, -x, +y, -y, +z, -z; Esc closes.
#pragma once

#include "scene/scene.hpp"
#include "view/window.hpp"

namespace voltra::view {

struct InputEffect {
  bool cameraMoved = false;
  bool quit = false;
};

// `mouseFree`, `keysFree`: false while the UI has them (the pointer over a panel, a field
// being typed in). `viewHeight`: the window's height in screen units (the cursor's, not pixels).
InputEffect applyInput(const InputState& input, CameraSettings& camera, const CameraSettings& home, double viewHeight,
                       bool mouseFree, bool keysFree);

}  // namespace voltra::view
