#include "scene/framing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace voltra {
namespace {

// The view's right, up and forward axes, orthonormal.
struct Axes {
  glm::dvec3 right, up, forward;
};

Axes axesOf(ViewAxes view) {
  const glm::dvec3 forward = glm::normalize(view.forward);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, view.up));
  return {right, glm::cross(right, forward), forward};
}

}  // namespace

BoxCorners worldCorners(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 origin, const glm::dmat3& indexToWorld) {
  BoxCorners corners;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    corners[c] = origin + indexToWorld * p;
  }
  return corners;
}

double fitPerspectiveDistance(std::span<const glm::dvec3> points, glm::dvec3 target, ViewAxes view, double fovDeg,
                              double aspect, double margin) {
  const Axes axes = axesOf(view);
  const double tanHalf = std::tan(fovDeg * std::numbers::pi / 360.0);
  double distance = 0.0, nearest = 0.0, extent = 0.0;
  for (const glm::dvec3& point : points) {
    const glm::dvec3 p = point - target;
    const double x = glm::dot(p, axes.right), y = glm::dot(p, axes.up), z = glm::dot(p, axes.forward);
    // The point at depth distance + z from the eye is inside when its offsets from the
    // axis are within tanHalf (times the aspect across) of that depth.
    distance = std::max(distance, std::max(std::abs(y), std::abs(x) / aspect) * margin / tanHalf - z);
    nearest = std::max(nearest, -z);
    extent = std::max(extent, glm::length(p));
  }
  // Points on the view's axis still need the eye in front of them.
  distance = std::max(distance, nearest + 1e-3 * extent);
  return distance > 0.0 ? distance : 1.0;
}

double fitOrthoHeight(std::span<const glm::dvec3> points, glm::dvec3 target, ViewAxes view, double aspect,
                      double margin) {
  const Axes axes = axesOf(view);
  double half = 0.0;
  for (const glm::dvec3& point : points) {
    const glm::dvec3 p = point - target;
    half = std::max({half, std::abs(glm::dot(p, axes.up)), std::abs(glm::dot(p, axes.right)) / aspect});
  }
  return half > 0.0 ? 2.0 * half * margin : 1.0;
}

}  // namespace voltra
