// Weights of a 2D point in a polygon of representations (thesis §5.2.2, transitions D7):
// barycentric coordinates in a triangle (eq. 5.10) and mean value coordinates in a polygon
// (eq. 5.11, Floater) in Hormann and Floater's robust signed form. The weights are the
// convex combination (5.3) of the representations' positions, so they must be >= 0 and sum
// to 1: a point on a vertex gets that vertex's unit weight, a point on an edge the linear
// interpolation of the edge's ends, and a point outside the polygon is first moved to the
// nearest point of its boundary.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::anim {

// (5.10); fails for a degenerate triangle (|D| below 1e-12 x its squared extent), naming it.
glm::dvec3 barycentric(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

// (5.11) for a simple polygon of at least 3 vertices in either orientation; fails for fewer
// vertices or a polygon of (nearly) zero area.
std::vector<double> meanValueWeights(glm::dvec2 p, std::span<const glm::dvec2> polygon);

// The point of the polygon's boundary nearest to `p`, with the edge it lies on (from vertex
// `edge` to `edge + 1`, cyclic) and its parameter along that edge in [0, 1].
struct BoundaryPoint {
  glm::dvec2 point{0.0};
  std::size_t edge = 0;
  double along = 0.0;
};
BoundaryPoint nearestBoundaryPoint(glm::dvec2 p, std::span<const glm::dvec2> polygon);

// A weight point's weights (D7): barycentric (5.10) in a triangle, mean value coordinates
// (5.11) in a larger polygon; outside, the nearest boundary point's; on a vertex (closer
// than 1e-14 of the polygon's size), that vertex's unit weight exactly. Fails for a
// degenerate polygon, naming it.
std::vector<double> weightState(glm::dvec2 p, std::span<const glm::dvec2> polygon);

// Even-odd rule; points on the boundary count as either.
bool insidePolygon(glm::dvec2 p, std::span<const glm::dvec2> polygon);

}  // namespace voltra::anim
