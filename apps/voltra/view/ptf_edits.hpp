// Edits of a drawn parameter transfer function (animation.ptf {"points"}) that keep it one
// Ptf::fromPoints accepts: the ends stay (0, 0) and (1, 1), inner points stay strictly
// between their neighbours in t and t'. Pure functions, for the transitions panel.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::view {

// The identity's two points where `points` has fewer than two; else `points`.
std::vector<glm::dvec2> ptfPointsOrIdentity(const std::vector<glm::dvec2>& points);

// A point at the middle of the widest gap in t (and midway in t' there).
std::vector<glm::dvec2> insertPtfPoint(std::vector<glm::dvec2> points);

// Inner point `index` moved to `to`, clamped strictly inside its neighbours (by a thousandth
// of their gap); the ends do not move.
std::vector<glm::dvec2> movePtfPoint(std::vector<glm::dvec2> points, std::size_t index, glm::dvec2 to);

// Inner point `index` removed; the ends stay.
std::vector<glm::dvec2> removePtfPoint(std::vector<glm::dvec2> points, std::size_t index);

}  // namespace voltra::view
