#include "scene/placement.hpp"

#include <algorithm>
#include <limits>

namespace voltra {

glm::dmat4 volumePlacement(const Volume& volume) {
  const glm::dmat3 a = volume.indexToWorld();
  glm::dmat4 m(a);
  m[3] = glm::dvec4(volume.origin, 1.0);
  return m;
}

glm::dmat4 besideVolume(const Volume& volume) {
  const glm::dmat4 toWorld = volumePlacement(volume);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  const glm::dvec3 dims(volume.dims());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? dims.x : 0.0, (corner & 2) ? dims.y : 0.0, (corner & 4) ? dims.z : 0.0);
    const glm::dvec3 world(toWorld * glm::dvec4(p, 1.0));
    lo = glm::min(lo, world);
    hi = glm::max(hi, world);
  }
  const glm::dvec3 extent = hi - lo;
  const double side = std::max({extent.x, extent.y, extent.z});
  glm::dmat4 m(side);
  m[3] = glm::dvec4(hi.x + 0.1 * side, lo.y, 0.5 * (lo.z + hi.z), 1.0);
  return m;
}

glm::dmat4 placementOf(const Volume& volume, const AnimationSettings& settings, Representation representation) {
  if (representation == Representation::kVolume) return volumePlacement(volume);
  const RepresentationPlacement& placement = settings.placements[std::size_t(representation)];
  if (placement.matrix) return *placement.matrix;
  // Several histograms (weight states) stand in a row, each a gap of a tenth beyond the last.
  const std::vector<Representation> histograms = settings.histograms();
  const auto slot = std::find(histograms.begin(), histograms.end(), representation) - histograms.begin();
  glm::dmat4 m = besideVolume(volume);
  if (slot < std::ptrdiff_t(histograms.size())) m[3] += double(slot) * 1.1 * m[0];
  return m;
}

BoxCorners placedSquareCorners(const glm::dmat4& placement, double lift) {
  BoxCorners corners{};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 local((corner & 1) ? 1.0 : 0.0, (corner & 2) ? 1.0 : 0.0, (corner & 4) ? lift : 0.0, 1.0);
    corners[std::size_t(corner)] = glm::dvec3(placement * local);
  }
  return corners;
}

}  // namespace voltra
