#include "reference/voxel_mask_sampling.hpp"

#include <cmath>

namespace voltra::reference {

double maskWeight(const VoxelMask& mask, glm::dvec3 p, Interpolation interpolation) {
  if (interpolation == Interpolation::kNearest) return mask.at(glm::ivec3(glm::floor(p)));
  const glm::dvec3 q = p - 0.5;
  const glm::dvec3 base = glm::floor(q);
  const glm::dvec3 f = q - base;
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 offset(corner & 1, (corner >> 1) & 1, corner >> 2);
    const glm::dvec3 w = glm::mix(1.0 - f, f, glm::dvec3(offset));
    sum += w.x * w.y * w.z * mask.at(glm::ivec3(base) + offset);
  }
  return sum;
}

}  // namespace voltra::reference
