#include "reference/sampling.hpp"

#include <cmath>

namespace voltra::reference {

VolumeSampler::VolumeSampler(const Volume& volume, Interpolation interpolation, GradientMethod gradient)
    : dims_(volume.dims()), interpolation_(interpolation), gradient_(gradient), storage_(volume.voxelCount()) {
  if (!volume.isSparse()) {
    for (std::size_t i = 0; i < storage_.size(); ++i) storage_[i] = volume.storageValue(i);
    return;
  }
  std::size_t i = 0;
  for (int z = 0; z < dims_.z; ++z)
    for (int y = 0; y < dims_.y; ++y)
      for (int x = 0; x < dims_.x; ++x) storage_[i++] = volume.storageValueAt({x, y, z});
}

template <typename T, typename VoxelFn>
T VolumeSampler::reconstruct(glm::dvec3 p, VoxelFn voxelAt) const {
  if (interpolation_ == Interpolation::kNearest) return voxelAt(glm::ivec3(glm::floor(p)));
  const glm::dvec3 q = p - 0.5;
  const glm::dvec3 cell = glm::floor(q);
  const glm::dvec3 f = q - cell;
  const glm::ivec3 i(cell);
  T result{};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const double w = (o.x ? f.x : 1.0 - f.x) * (o.y ? f.y : 1.0 - f.y) * (o.z ? f.z : 1.0 - f.z);
    result += w * voxelAt(i + o);
  }
  return result;
}

double VolumeSampler::value(glm::dvec3 p) const {
  return reconstruct<double>(p, [&](glm::ivec3 i) { return voxel(i); });
}

glm::dvec3 VolumeSampler::voxelGradient(glm::ivec3 i) const {
  const glm::ivec3 c = clampIndex(i);
  auto at = [&](int dx, int dy, int dz) { return voxel(c + glm::ivec3(dx, dy, dz)); };
  return 0.5 * glm::dvec3(at(1, 0, 0) - at(-1, 0, 0), at(0, 1, 0) - at(0, -1, 0), at(0, 0, 1) - at(0, 0, -1));
}

glm::dvec3 VolumeSampler::gradient(glm::dvec3 p) const {
  if (gradient_ == GradientMethod::kStored) {
    return reconstruct<glm::dvec3>(p, [&](glm::ivec3 i) { return voxelGradient(i); });
  }
  return 0.5 * glm::dvec3(value(p + glm::dvec3(1, 0, 0)) - value(p - glm::dvec3(1, 0, 0)),
                          value(p + glm::dvec3(0, 1, 0)) - value(p - glm::dvec3(0, 1, 0)),
                          value(p + glm::dvec3(0, 0, 1)) - value(p - glm::dvec3(0, 0, 1)));
}

glm::dvec4 VolumeSampler::classified(glm::dvec3 p, const TransferLut& lut, const WindowMap& window) const {
  return reconstruct<glm::dvec4>(p, [&](glm::ivec3 i) {
    const glm::dvec4 c = lut.lookup(window.apply(voxel(i)));
    return glm::dvec4(glm::dvec3(c) * c.a, c.a);
  });
}

}  // namespace voltra::reference
