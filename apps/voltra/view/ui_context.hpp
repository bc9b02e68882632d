// Dear ImGui's context and its GLFW backend for the window, owned together. No imgui.ini
// is written: the panels' places come from the code, not from the folder the viewer ran in.
#pragma once

#include "view/window.hpp"

namespace voltra::view {

class UiContext {
 public:
  explicit UiContext(Window& window);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  // Starts a UI frame (after the Vulkan backend's NewFrame).
  void newFrame();
  // True while the pointer or the keyboard is the UI's (over a panel, typing in a field).
  bool wantsMouse() const;
  bool wantsKeyboard() const;
};

}  // namespace voltra::view
