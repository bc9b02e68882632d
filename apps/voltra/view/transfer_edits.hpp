// Edits of a transfer function's control points, as the editor panel and scripts make
// them: each returns a valid function (values in [0, 1], in order) or throws naming the
// problem, so a bad scripted edit is one error line and the shown function never breaks.
#pragma once

#include <cstddef>

#include "volume/transfer_function.hpp"

namespace voltra::view {

// Inserts a point at its value's place (after the points of equal value); returns its index.
std::size_t addPoint(TransferFunction& function, ControlPoint point);

// Moves point `index` to `value` and `alpha` (the value clamped between its neighbours,
// both clamped to [0, 1]), keeping its colour.
void movePoint(TransferFunction& function, std::size_t index, double value, double alpha);

// Replaces the colour of point `index` (its alpha stays).
void recolourPoint(TransferFunction& function, std::size_t index, glm::dvec3 rgb);

// Removes point `index`; the last two points stay (a function needs a point on each side).
void deletePoint(TransferFunction& function, std::size_t index);

}  // namespace voltra::view
