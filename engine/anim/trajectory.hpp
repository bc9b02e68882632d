// A voxel's path between its positions in two representations (transitions D5, D6): the
// control polygon of its Bezier curve, in world space (affine invariance makes world and
// eye space give the same points). Degree 1: g -> h. Degree 2: g, h + l n_h, h. Degree 3:
// g, g + kappa (g - c), h + l n_h, h, so that voxels leave away from the volume's centre c.
// n_h is the destination's local +z in world units of its frame (l = 1 lifts by one plane
// width). A reverse transition (histogram -> volume) runs the same polygon backwards.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace voltra::anim {

struct TrajectoryShape {
  int degree = 1;
  double lift = 1.0;     // l
  double outward = 1.0;  // kappa
};

struct ControlPolygon {
  std::array<glm::dvec3, 4> points{};  // points[0..degree]
  int degree = 1;
};

// `grid`: the voxel's world position in the volume; `histogramLocal` its local position in
// the histogram placed by `histogramPlacement`; `volumeCentre` in world coordinates.
// `reverse`: from the histogram to the volume.
ControlPolygon controlPolygon(const glm::dvec3& grid, const glm::dvec3& histogramLocal,
                              const glm::dmat4& histogramPlacement, const glm::dvec3& volumeCentre,
                              const TrajectoryShape& shape, bool reverse);

}  // namespace voltra::anim
