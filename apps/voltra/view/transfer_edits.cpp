#include "view/transfer_edits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace voltra::view {
namespace {

void checkIndex(const TransferFunction& function, std::size_t index) {
  if (index >= function.points().size())
    fail("transfer function point ", index, ": there are ", function.points().size(), " points (from 0)");
}

}  // namespace

std::size_t addPoint(TransferFunction& function, ControlPoint point) {
  std::vector<ControlPoint> points = function.points();
  const auto at = std::upper_bound(points.begin(), points.end(), point.value,
                                   [](double v, const ControlPoint& p) { return v < p.value; });
  const std::size_t index = static_cast<std::size_t>(at - points.begin());
  points.insert(at, point);
  function = TransferFunction(std::move(points));  // checks the point's value and colour
  return index;
}

void movePoint(TransferFunction& function, std::size_t index, double value, double alpha) {
  checkIndex(function, index);
  if (!std::isfinite(value) || !std::isfinite(alpha)) fail("transfer function point ", index, ": not a finite value");
  std::vector<ControlPoint> points = function.points();
  const double lo = index > 0 ? points[index - 1].value : 0.0;
  const double hi = index + 1 < points.size() ? points[index + 1].value : 1.0;
  points[index].value = std::clamp(value, lo, hi);
  points[index].rgba.a = std::clamp(alpha, 0.0, 1.0);
  function = TransferFunction(std::move(points));
}

void recolourPoint(TransferFunction& function, std::size_t index, glm::dvec3 rgb) {
  checkIndex(function, index);
  std::vector<ControlPoint> points = function.points();
  points[index].rgba = glm::dvec4(rgb, points[index].rgba.a);
  function = TransferFunction(std::move(points));
}

void deletePoint(TransferFunction& function, std::size_t index) {
  checkIndex(function, index);
  if (function.points().size() <= 2) fail("transfer function: cannot delete a point of the last two");
  std::vector<ControlPoint> points = function.points();
  points.erase(points.begin() + static_cast<std::ptrdiff_t>(index));
  function = TransferFunction(std::move(points));
}

}  // namespace voltra::view
