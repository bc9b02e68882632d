// Bezier curves of degree 1 to 3 by De Casteljau (thesis Fig. 5.3), value and tangent; the
// C++ twin of the trajectory shader (shaders/lib/trajectory.glsl, to come), templated so
// that float reproduces the shader's arithmetic and double is the reference. At u = 0 and
// u = 1 every convex combination (1 - u) a + u b returns a or b exactly, so the ends are
// the first and last control points bit for bit.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "core/error.hpp"

namespace voltra::anim {

template <typename T>
using Point3 = glm::vec<3, T>;

template <typename T>
struct CurvePoint {
  Point3<T> position;
  Point3<T> tangent;  // dC/du
};

// (1 - u) a + u b, written so that u = 0 gives a and u = 1 gives b exactly.
template <typename T>
Point3<T> lerp(const Point3<T>& a, const Point3<T>& b, T u) {
  return (T(1) - u) * a + u * b;
}

// The curve of `degree` (1..3) through points[0..degree] at u in [0, 1]:
// b_i^(r) = (1 - u) b_i^(r-1) + u b_(i+1)^(r-1), C = b_0^(n), C' = n (b_1^(n-1) - b_0^(n-1)).
template <typename T>
CurvePoint<T> deCasteljau(const std::array<Point3<T>, 4>& points, int degree, T u) {
  if (degree < 1 || degree > 3) fail("Bezier degree ", degree, " is not 1, 2 or 3");
  std::array<Point3<T>, 4> b = points;
  for (int r = 1; r < degree; ++r) {
    for (int i = 0; i + r <= degree; ++i) b[i] = lerp(b[i], b[i + 1], u);
  }
  // b[0], b[1] are now b_0^(n-1), b_1^(n-1).
  return {lerp(b[0], b[1], u), T(degree) * (b[1] - b[0])};
}

}  // namespace voltra::anim
