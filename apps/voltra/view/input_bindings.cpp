#include "view/input_bindings.hpp"

#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "view/camera_controller.hpp"

namespace voltra::view {
namespace {

constexpr double kDegreesPerPixel = 0.3;
constexpr double kKeyDegrees = 5.0;
constexpr double kKeyPan = 0.05;  // view heights
constexpr double kZoomPerNotch = 1.1;

}  // namespace

InputEffect applyInput(const InputState& input, CameraSettings& camera, const CameraSettings& home, double viewHeight,
                       bool mouseFree, bool keysFree) {
  InputEffect effect;
  if (mouseFree) {
    const glm::dvec2 drag = input.drag;
    const bool moved = drag.x != 0.0 || drag.y != 0.0;
    if (moved && input.buttons[0] && !input.shift) {
      camera = orbit(camera, -drag.x * kDegreesPerPixel, drag.y * kDegreesPerPixel);
      effect.cameraMoved = true;
    } else if (moved && (input.buttons[1] || (input.buttons[0] && input.shift))) {
      camera = pan(camera, glm::dvec2(-drag.x, drag.y) / std::max(viewHeight, 1.0));
      effect.cameraMoved = true;
    } else if (moved && input.buttons[2]) {
      camera = zoom(camera, std::exp(-drag.y * 0.01));
      effect.cameraMoved = true;
    }
    if (input.scroll != 0.0) {
      camera = zoom(camera, std::pow(kZoomPerNotch, input.scroll));
      effect.cameraMoved = true;
    }
  }
  if (keysFree) {
    for (int key : input.keys) {
      const double sign = key == GLFW_KEY_LEFT || key == GLFW_KEY_DOWN ? -1.0 : 1.0;
      switch (key) {
        case GLFW_KEY_LEFT:
        case GLFW_KEY_RIGHT:
          camera = input.shift ? pan(camera, {sign * kKeyPan, 0.0}) : orbit(camera, sign * kKeyDegrees, 0.0);
          break;
        case GLFW_KEY_UP:
        case GLFW_KEY_DOWN:
          camera = input.shift ? pan(camera, {0.0, sign * kKeyPan}) : orbit(camera, 0.0, sign * kKeyDegrees);
          break;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD: camera = zoom(camera, kZoomPerNotch); break;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT: camera = zoom(camera, 1.0 / kZoomPerNotch); break;
        case GLFW_KEY_R: camera = home; break;
        case GLFW_KEY_1:
        case GLFW_KEY_2:
        case GLFW_KEY_3:
        case GLFW_KEY_4:
        case GLFW_KEY_5:
        case GLFW_KEY_6: camera = axisView(camera, static_cast<AxisView>(key - GLFW_KEY_1), *home.up); break;
        case GLFW_KEY_ESCAPE: effect.quit = true; continue;
        default: continue;
      }
      effect.cameraMoved = true;
    }
  }
  return effect;
}

}  // namespace voltra::view
