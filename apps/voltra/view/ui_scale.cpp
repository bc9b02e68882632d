#include "view/ui_scale.hpp"

#include <algorithm>
#include <cmath>

namespace voltra::view {

double pixelRatio(glm::ivec2 framebuffer, glm::ivec2 window) {
  if (framebuffer.x <= 0 || framebuffer.y <= 0 || window.x <= 0 || window.y <= 0) return 1.0;
  return std::max(double(framebuffer.x) / window.x, double(framebuffer.y) / window.y);
}

double chooseUiScale(glm::dvec2 contentScale, glm::ivec2 framebuffer, glm::ivec2 window,
                     std::optional<double> override) {
  double scale = override ? *override : std::max(contentScale.x, contentScale.y) / pixelRatio(framebuffer, window);
  if (!std::isfinite(scale) || scale <= 0.0) scale = 1.0;
  return std::clamp(scale, kMinUiScale, kMaxUiScale);
}

}  // namespace voltra::view
