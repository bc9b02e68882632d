// C++ twin of shaders/lib/projection.glsl, in double: a world point on the raycaster's
// image (framebuffer coordinates, pixel centres at +0.5), its depth in the raycaster's metric,
// the pixels one world unit covers there, and whether Vulkan's clipping keeps it.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "scene/view_frame.hpp"

namespace voltra::reference {

struct ProjectedPoint {
  glm::dvec2 pixel{0.0};  // framebuffer coordinates: x right, y down, the image's corner at 0
  double depth = 0.0;
  double pixelsPerWorldUnit = 0.0;
  bool inside = false;  // within the clip volume (in front of the eye, inside the view)
};

inline ProjectedPoint projectPoint(glm::dvec3 world, const ViewFrame& frame, glm::ivec2 image) {
  const glm::dvec3 d = world - frame.eye;
  const double z = glm::dot(d, frame.forward);
  glm::dvec2 plane(glm::dot(d, frame.right) / frame.halfExtent.x, -glm::dot(d, frame.up) / frame.halfExtent.y);
  ProjectedPoint p;
  if (frame.perspective) {
    plane /= z;
    p.depth = glm::length(d);
    p.pixelsPerWorldUnit = image.y / (2.0 * frame.halfExtent.y * z);
    p.inside = z > 0.0;
  } else {
    p.depth = z;
    p.pixelsPerWorldUnit = image.y / (2.0 * frame.halfExtent.y);
    p.inside = z >= 0.0;
  }
  p.inside = p.inside && std::abs(plane.x) <= 1.0 && std::abs(plane.y) <= 1.0;
  p.pixel = (plane + 1.0) * 0.5 * glm::dvec2(image);
  return p;
}

}  // namespace voltra::reference
