// C++ twin of shaders/lib/ray.glsl, in double precision, with an exact slab test.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "scene/ray_geometry.hpp"

namespace voltra::reference {

struct CameraRay {
  glm::dvec3 origin;     // index space
  glm::dvec3 direction;  // index units per world unit
  glm::dvec3 viewWorld;  // towards the eye, unit, world space
};

inline glm::dvec2 imagePlanePoint(const RayGeometry& g, int width, int height, int x, int y) {
  const glm::dvec2 offset(x + 0.5 - 0.5 * width, 0.5 * height - y - 0.5);
  return offset * (2.0 * g.frame.halfExtent / glm::dvec2(width, height));
}

inline CameraRay cameraRay(const RayGeometry& g, int width, int height, int x, int y) {
  const glm::dvec2 q = imagePlanePoint(g, width, height, x, y);
  if (g.frame.perspective) {
    const double inverseLength = 1.0 / std::sqrt(1.0 + glm::dot(q, q));
    return {g.origin, (g.forward + q.x * g.right + q.y * g.up) * inverseLength,
            -(g.frame.forward + q.x * g.frame.right + q.y * g.frame.up) * inverseLength};
  }
  return {g.origin + q.x * g.right + q.y * g.up, g.forward, -g.frame.forward};
}

// [tEnter, tExit] of the ray inside [0, boxMax]; a ray parallel to a slab is inside it
// when its origin lies within the closed slab.
inline std::optional<glm::dvec2> intersectBox(glm::dvec3 origin, glm::dvec3 direction, glm::dvec3 boxMax) {
  double tEnter = -std::numeric_limits<double>::infinity();
  double tExit = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) {
      if (origin[i] < 0.0 || origin[i] > boxMax[i]) return std::nullopt;
      continue;
    }
    double t0 = (0.0 - origin[i]) / direction[i];
    double t1 = (boxMax[i] - origin[i]) / direction[i];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (!(tExit > tEnter)) return std::nullopt;
  return glm::dvec2(tEnter, tExit);
}

}  // namespace voltra::reference
