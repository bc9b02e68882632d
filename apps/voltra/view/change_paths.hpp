// Which edits a Renderer takes through its change paths (transfer function, window, step,
// early termination, camera, jitter seed, a transition's k) and which rebuild it: the viewer's
// panels promise one or the other, and render_levels.cpp acts on this decision.
#pragma once

#include "scene/scene.hpp"

namespace voltra::view {

// True where `a` and `b` differ only in what a Renderer's change paths or render() take
// (transfer function, window, step, early termination, camera, jitter seed, animation k).
bool sameExceptChangePaths(const Scene& a, const Scene& b);

}  // namespace voltra::view
