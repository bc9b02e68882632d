#include "anim/trajectory.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace voltra::anim {

ControlPolygon controlPolygon(const glm::dvec3& grid, const glm::dvec3& histogramLocal,
                              const glm::dmat4& histogramPlacement, const glm::dvec3& volumeCentre,
                              const TrajectoryShape& shape, bool reverse) {
  if (shape.degree < 1 || shape.degree > 3) fail("animation.degree: ", shape.degree, " is not 1, 2 or 3");
  const auto place = [&](const glm::dvec3& local) { return glm::dvec3(histogramPlacement * glm::dvec4(local, 1.0)); };
  const glm::dvec3 h = place(histogramLocal);
  // The lift is taken in the histogram's local frame, so it scales with the plane.
  const glm::dvec3 lifted = place(histogramLocal + glm::dvec3(0.0, 0.0, shape.lift));
  ControlPolygon polygon;
  polygon.degree = shape.degree;
  switch (shape.degree) {
    case 1: polygon.points = {grid, h, h, h}; break;
    case 2: polygon.points = {grid, lifted, h, h}; break;
    default: polygon.points = {grid, grid + shape.outward * (grid - volumeCentre), lifted, h}; break;
  }
  if (reverse) std::reverse(polygon.points.begin(), polygon.points.begin() + shape.degree + 1);
  return polygon;
}

}  // namespace voltra::anim
