#include "view/ptf_edits.hpp"

#include <algorithm>

namespace voltra::view {

std::vector<glm::dvec2> ptfPointsOrIdentity(const std::vector<glm::dvec2>& points) {
  if (points.size() >= 2) return points;
  return {{0.0, 0.0}, {1.0, 1.0}};
}

std::vector<glm::dvec2> insertPtfPoint(std::vector<glm::dvec2> points) {
  points = ptfPointsOrIdentity(points);
  std::size_t widest = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i)
    if (points[i + 1].x - points[i].x > points[widest + 1].x - points[widest].x) widest = i;
  points.insert(points.begin() + std::ptrdiff_t(widest) + 1, 0.5 * (points[widest] + points[widest + 1]));
  return points;
}

std::vector<glm::dvec2> movePtfPoint(std::vector<glm::dvec2> points, std::size_t index, glm::dvec2 to) {
  if (index == 0 || index + 1 >= points.size()) return points;
  const glm::dvec2 before = points[index - 1], after = points[index + 1];
  const glm::dvec2 margin = 1e-3 * (after - before);
  points[index] = glm::clamp(to, before + margin, after - margin);
  return points;
}

std::vector<glm::dvec2> removePtfPoint(std::vector<glm::dvec2> points, std::size_t index) {
  if (index == 0 || index + 1 >= points.size()) return points;
  points.erase(points.begin() + std::ptrdiff_t(index));
  return points;
}

}  // namespace voltra::view
