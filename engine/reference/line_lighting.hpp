// C++ twin of shaders/lib/line_lighting.glsl: the corrected Zoeckler terms of an illuminated
// line, and the brute-force maximum over the line's normals they must equal (tests).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace voltra::reference {

// (ka + kd (L.N)^p, ks max(V.R, 0)^n) for unit tangent, light and view vectors.
inline glm::dvec2 lineLightingTerms(glm::dvec3 tangent, glm::dvec3 light, glm::dvec3 view, const ShadingSettings& k,
                                    double diffuseExponent) {
  const double lt = glm::dot(light, tangent), vt = glm::dot(view, tangent);
  const double sinL = std::sqrt(std::max(1.0 - lt * lt, 0.0));
  const double sinV = std::sqrt(std::max(1.0 - vt * vt, 0.0));
  const double reflection = std::max(sinL * sinV - lt * vt, 0.0);
  return {k.ka + k.kd * std::pow(sinL, diffuseExponent), k.ks * std::pow(reflection, k.shininess)};
}

// The largest L.N and V.R over `samples` normals perpendicular to the tangent (R = 2 (N.L) N - L).
inline glm::dvec2 bruteForceLineMaxima(glm::dvec3 tangent, glm::dvec3 light, glm::dvec3 view, int samples) {
  const glm::dvec3 helper = std::abs(tangent.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(tangent, helper));
  const glm::dvec3 w = glm::cross(tangent, u);
  glm::dvec2 best(-2.0);
  for (int i = 0; i < samples; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / samples;
    const glm::dvec3 n = std::cos(angle) * u + std::sin(angle) * w;
    const glm::dvec3 r = 2.0 * glm::dot(n, light) * n - light;
    best = glm::max(best, glm::dvec2(glm::dot(light, n), glm::dot(view, r)));
  }
  return best;
}

}  // namespace voltra::reference
