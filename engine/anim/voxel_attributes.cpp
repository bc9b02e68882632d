#include "anim/voxel_attributes.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "volume/splat_visibility.hpp"

namespace voltra::anim {

glm::dvec3 indexGradient(const Volume& volume, glm::ivec3 i) {
  const glm::ivec3 last = volume.dims() - 1;
  const auto value = [&](glm::ivec3 j) { return volume.storageValueAt(glm::clamp(j, glm::ivec3(0), last)); };
  glm::dvec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    glm::ivec3 step(0);
    step[axis] = 1;
    g[axis] = 0.5 * (value(i + step) - value(i - step));
  }
  return g;
}

glm::dmat3 gradientToWorld(const Volume& volume, const WindowMap& window) {
  // Index coordinates p map to world A p, so a gradient transforms with A^-T.
  return glm::transpose(glm::inverse(volume.indexToWorld())) * window.scale;
}

bool selected(const Volume& volume, const VoxelSelection& selection, glm::ivec3 i, double raw) {
  if (selection.window && !(raw >= selection.window->x && raw <= selection.window->y)) return false;
  if (!selection.sphere && !selection.box) return true;
  const glm::dvec3 centre = volume.origin + volume.indexToWorld() * (glm::dvec3(i) + 0.5);
  if (selection.sphere) {
    const double radius = 0.5 * selection.sphere->diameter;
    const glm::dvec3 offset = centre - selection.sphere->centre;
    if (glm::dot(offset, offset) > radius * radius) return false;
  }
  if (selection.box) {
    if (glm::any(glm::lessThan(centre, selection.box->min)) || glm::any(glm::greaterThan(centre, selection.box->max)))
      return false;
  }
  return true;
}

VoxelAttributes computeVoxelAttributes(const Volume& volume, const WindowMap& window, const TransferLut& splatLut,
                                       const VoxelSelection& selection) {
  const glm::ivec3 dims = volume.dims();
  if (std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z) > std::size_t(UINT32_MAX))
    fail("a transition animates at most 2^32 - 1 voxels; the volume has ", dims.x, "x", dims.y, "x", dims.z);
  VoxelAttributes attributes;
  attributes.dims = dims;
  const glm::dmat3 toWorld = gradientToWorld(volume, window);
  for (int z = 0; z < dims.z; ++z) {
    for (int y = 0; y < dims.y; ++y) {
      for (int x = 0; x < dims.x; ++x) {
        const glm::ivec3 i(x, y, z);
        const double storage = volume.storageValueAt(i);
        const double windowed = window.apply(storage);
        if (!shownAsSplat(splatLut, windowed)) continue;
        if (!selection.empty() && !selected(volume, selection, i, volume.rawValueAt(i))) continue;
        AnimatedVoxel voxel;
        voxel.index = uint32_t(volume.index(x, y, z));
        voxel.grid = i;
        voxel.intensity = windowed;
        voxel.gradient = glm::length(toWorld * indexGradient(volume, i));
        attributes.gradientMax = std::max(attributes.gradientMax, voxel.gradient);
        attributes.voxels.push_back(voxel);
      }
    }
  }
  return attributes;
}

}  // namespace voltra::anim
