// The scale of the viewer's UI (fonts, widget sizes) for the window's screen. GLFW reports a
// content scale (the monitor's DPI over 96, or the backing scale on macOS) and two sizes: the
// window's in screen units, in which the cursor and Dear ImGui's coordinates are given, and
// the framebuffer's in pixels. Dear ImGui already draws screen units at the framebuffer's
// pixel ratio (DisplayFramebufferScale), so the UI is scaled by what that ratio leaves of the
// content scale: an X11 or Windows screen at 2x (window = framebuffer) by 2, a Retina screen
// (framebuffer = 2 x window) by 1.
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace voltra::view {

inline constexpr double kMinUiScale = 0.5;
inline constexpr double kMaxUiScale = 4.0;

// Pixels per screen unit: framebuffer over window (1 while either is empty, minimised).
double pixelRatio(glm::ivec2 framebuffer, glm::ivec2 window);

// `override` (--ui-scale) where given, else the larger content scale axis over the pixel
// ratio; clamped to [kMinUiScale, kMaxUiScale] (a broken monitor report of 0 or 100 stays usable).
double chooseUiScale(glm::dvec2 contentScale, glm::ivec2 framebuffer, glm::ivec2 window,
                     std::optional<double> override = std::nullopt);

}  // namespace voltra::view
