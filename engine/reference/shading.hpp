// C++ twin of shaders/lib/shading.glsl: Blinn-Phong terms, shaded colours.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace voltra::reference {

// (ka + kd max(N.L, 0), ks max(N.H, 0)^n); (1, 0) without a surface.
inline glm::dvec2 blinnPhongTerms(glm::dvec3 gradientWorld, bool hasSurface, glm::dvec3 view, glm::dvec3 light,
                                  const ShadingSettings& k) {
  const double len = glm::length(gradientWorld);
  if (!hasSurface || len <= 0.0) return {1.0, 0.0};
  glm::dvec3 normal = gradientWorld / len;
  if (glm::dot(normal, view) < 0.0) normal = -normal;
  const double diffuse = std::max(glm::dot(normal, light), 0.0);
  glm::dvec3 halfway = light + view;
  const double halfwayLength = glm::length(halfway);
  halfway = halfwayLength > 0.0 ? halfway / halfwayLength : glm::dvec3(0.0);
  const double specular = std::pow(std::max(glm::dot(normal, halfway), 0.0), k.shininess);
  return {k.ka + k.kd * diffuse, k.ks * specular};
}

inline glm::dvec3 shadeColor(glm::dvec3 color, glm::dvec2 terms) {
  return glm::min(color * terms.x + terms.y, glm::dvec3(1.0));
}

inline glm::dvec3 shadePremultiplied(glm::dvec3 color, double alpha, glm::dvec2 terms) {
  return glm::min(color * terms.x + alpha * terms.y, glm::dvec3(alpha));
}

}  // namespace voltra::reference
