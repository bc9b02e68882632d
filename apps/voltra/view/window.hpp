// The viewer's window (GLFW, no client API: Vulkan draws into it) and the input it gathers
// between frames. Opening it is the first thing `voltra view` does: without a display it
// fails with one line before anything else is loaded.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

struct GLFWwindow;

namespace voltra::view {

// What the user did since the last frame, gathered by the window's callbacks.
struct InputState {
  glm::dvec2 cursor{0.0};
  glm::dvec2 drag{0.0};                     // cursor motion while a button is held, in window pixels
  bool buttons[3] = {false, false, false};  // left, right, middle
  double scroll = 0.0;
  std::vector<int> keys;  // GLFW key codes pressed (and repeated)
  bool shift = false;
  bool any = false;  // anything at all happened
};

// Throws where there is no display to open a window on (DISPLAY and WAYLAND_DISPLAY unset).
void requireDisplay();

class Window {
 public:
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  std::vector<std::string> vulkanExtensions() const;
  VkSurfaceKHR createSurface(VkInstance instance) const;
  // Pixels (HiDPI: more than the window's size in screen units); 0 x 0 while minimised.
  glm::ivec2 framebufferSize() const;
  // Screen units, which the cursor's coordinates are in (on a Retina screen half the pixels).
  glm::ivec2 windowSize() const;
  // The monitor's content scale as GLFW reports it (1 under Xvfb).
  glm::dvec2 contentScale() const;
  void setSize(int width, int height);
  bool shouldClose() const;
  void requestClose();

  // Polls (or, with `waitSeconds` > 0, waits up to that long for) events.
  void pollEvents(double waitSeconds);
  // The input gathered since the last take, then cleared (buttons stay as held).
  InputState takeInput();
  InputState& input() { return input_; }

 private:
  GLFWwindow* window_ = nullptr;
  InputState input_;
};

}  // namespace voltra::view
