// C++ twin of shaders/lib/geometry_layer.glsl, and the layer image the reference's splats
// and lines leave: premultiplied colour and depth moments per pixel (row 0 at the top).
#pragma once

#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::reference {

struct LayerImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> color;    // premultiplied (OIT: resolved)
  std::vector<glm::dvec2> moments;  // sum of alpha depth, sum of alpha
  LayerImage(int w, int h) : width(w), height(h), color(std::size_t(w) * h, glm::dvec4(0.0)), moments(color.size()) {}
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  // The layer's depth at a pixel (alpha-weighted mean), 0 where it holds nothing.
  double depth(std::size_t i) const { return moments[i].y > 0.0 ? moments[i].x / moments[i].y : 0.0; }
};

inline double oitWeight(double depth, double depthScale, double alpha) {
  const double z = depth / depthScale;
  return alpha * std::clamp(0.03 / (1e-5 + z * z * z * z), 1e-2, 3e3);
}

inline glm::dvec4 resolveOit(glm::dvec4 accumulated, double revealage) {
  const glm::dvec3 average = glm::dvec3(accumulated) / std::max(accumulated.a, 1e-30);
  const double alpha = 1.0 - revealage;
  return glm::dvec4(average * alpha, alpha);
}

}  // namespace voltra::reference
