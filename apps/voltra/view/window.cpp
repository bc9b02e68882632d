#include "view/window.hpp"

#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.hpp"

namespace voltra::view {
namespace {

std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void onGlfwError(int, const char* description) { lastGlfwError() = description ? description : "unknown error"; }

InputState& stateOf(GLFWwindow* window) { return static_cast<Window*>(glfwGetWindowUserPointer(window))->input(); }

void onCursor(GLFWwindow* window, double x, double y) {
  InputState& s = stateOf(window);
  const glm::dvec2 position(x, y);
  if (s.buttons[0] || s.buttons[1] || s.buttons[2]) s.drag += position - s.cursor;
  s.cursor = position;
  s.any = true;
}

void onButton(GLFWwindow* window, int button, int action, int mods) {
  InputState& s = stateOf(window);
  if (button >= 0 && button < 3) s.buttons[button] = action == GLFW_PRESS;
  s.shift = (mods & GLFW_MOD_SHIFT) != 0;
  s.any = true;
}

void onScroll(GLFWwindow* window, double, double dy) {
  InputState& s = stateOf(window);
  s.scroll += dy;
  s.any = true;
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
  InputState& s = stateOf(window);
  s.shift = (mods & GLFW_MOD_SHIFT) != 0;
  if (action == GLFW_PRESS || action == GLFW_REPEAT) s.keys.push_back(key);
  s.any = true;
}

}  // namespace

void requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    fail("no display: DISPLAY is not set (voltra view opens a window; without a screen, run it under xvfb-run)");
  }
}

Window::Window(int width, int height, const std::string& title) {
  requireDisplay();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  glfwSetErrorCallback(&onGlfwError);
  if (!glfwInit()) fail("cannot open the display '", display && *display ? display : wayland, "': ", lastGlfwError());
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    fail("GLFW finds no Vulkan loader that can present to a window: ", lastGlfwError());
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    fail("cannot create a ", width, "x", height, " window: ", lastGlfwError());
  }
  glfwSetWindowUserPointer(window_, this);
  // Installed before Dear ImGui's, which call these after theirs.
  glfwSetCursorPosCallback(window_, &onCursor);
  glfwSetMouseButtonCallback(window_, &onButton);
  glfwSetScrollCallback(window_, &onScroll);
  glfwSetKeyCallback(window_, &onKey);
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  input_.cursor = {x, y};
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::vulkanExtensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) fail("GLFW names no Vulkan instance extensions for a window surface: ", lastGlfwError());
  return std::vector<std::string>(names, names + count);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS) fail("glfwCreateWindowSurface failed (VkResult ", int(result), "): ", lastGlfwError());
  return surface;
}

glm::ivec2 Window::framebufferSize() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {width, height};
}

glm::ivec2 Window::windowSize() const {
  int width = 0, height = 0;
  glfwGetWindowSize(window_, &width, &height);
  return {width, height};
}

glm::dvec2 Window::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window_, &x, &y);
  return {x, y};
}

void Window::setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::pollEvents(double waitSeconds) {
  if (waitSeconds > 0.0) {
    glfwWaitEventsTimeout(waitSeconds);
  } else {
    glfwPollEvents();
  }
}

InputState Window::takeInput() {
  InputState taken = input_;
  input_.drag = {0.0, 0.0};
  input_.scroll = 0.0;
  input_.keys.clear();
  input_.any = false;
  return taken;
}

}  // namespace voltra::view
