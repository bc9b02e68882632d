// Dear ImGui's context and its GLFW backend for the window, owned together. No imgui.ini
// is written: the panels' places come from the code, not from the folder the viewer ran in.
// The UI is scaled for the screen once, at the start (ui_scale.hpp): the font is rasterised
// at its size in framebuffer pixels, so text stays sharp, and the style's sizes scaled.
#pragma once

#include "view/window.hpp"

namespace voltra::view {

class UiContext {
 public:
  // `scale`: chooseUiScale's for the window (--ui-scale or the monitor's).
  UiContext(Window& window, double scale);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  // Starts a UI frame (after the Vulkan backend's NewFrame).
  void newFrame();
  // True while the pointer or the keyboard is the UI's (over a panel, typing in a field).
  bool wantsMouse() const;
  bool wantsKeyboard() const;
  // The UI's scale: panels multiply their fixed sizes (in screen units) by it.
  float scale() const { return scale_; }

 private:
  float scale_ = 1.0f;
};

}  // namespace voltra::view
