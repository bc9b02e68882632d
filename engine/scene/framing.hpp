// Framing in the view: how far from its target a perspective camera stands, or how tall
// an orthographic view is, so that given points (the corners of boxes) fit the image with
// a margin.
#pragma once

#include <array>
#include <span>

#include <glm/glm.hpp>

namespace voltra {

using BoxCorners = std::array<glm::dvec3, 8>;

// The eight world corners of the index box [lo, hi) of a volume at `origin` with the
// index-to-world matrix `indexToWorld`.
BoxCorners worldCorners(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 origin, const glm::dmat3& indexToWorld);

struct ViewAxes {
  glm::dvec3 forward;  // from the eye towards the target, unit
  glm::dvec3 up;       // any vector not parallel to forward
};

// The distance from `target` back along `view.forward` at which every point lies inside
// the perspective view of vertical field `fovDeg` and `aspect` (width / height), with each
// point's offset from the view's axis scaled by `margin` (1.05: 5% to spare), and the eye
// in front of every point.
double fitPerspectiveDistance(std::span<const glm::dvec3> points, glm::dvec3 target, ViewAxes view, double fovDeg,
                              double aspect, double margin);

// The orthographic view height that holds every point, with the same margin.
double fitOrthoHeight(std::span<const glm::dvec3> points, glm::dvec3 target, ViewAxes view, double aspect,
                      double margin);

}  // namespace voltra
