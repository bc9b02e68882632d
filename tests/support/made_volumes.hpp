// Volumes the default-scene tests make themselves, shaped like the data users bring: a
// ball in a background (a scan's object), a long bright tail (vessels in an MRI), labels.
#pragma once

#include <cmath>
#include <random>

#include <glm/glm.hpp>

#include "volume/volume.hpp"

namespace voltra::test {

// A ball of `object` centred at `centre` (index units) with `radius` voxels in
// `background`, each voxel with uniform noise of +-`noise` (+-`backgroundNoise` outside).
// Shaded scenes of 16-bit data with a range this small quantise their stored gradients
// (RGBA16) to a few codes: the tests that shade noisy data use float or 8-bit voxels.
inline Volume madeBall(glm::ivec3 dims, VoxelType type, glm::dvec3 centre, double radius, double background,
                       double object, double noise, double backgroundNoise, unsigned seed = 1) {
  Volume volume(dims, type);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const bool inside = glm::length(glm::dvec3(x, y, z) + 0.5 - centre) < radius;
        const double value = inside ? object + noise * jitter(random) : background + backgroundNoise * jitter(random);
        volume.setRawValue(volume.index(x, y, z), value);
      }
  return volume;
}

// A centred ball of radius 0.3 of the box (100 +- 10 in exact 0, float), 2% of whose voxels are
// far brighter (300 to 1000), as vessels and fat are in an MRI: most rays through the ball
// meet one of them, so its 99.5th percentile lies in the tail.
inline Volume madeBrightTail(glm::ivec3 dims) {
  Volume volume = madeBall(dims, VoxelType::kFloat32, glm::dvec3(dims) * 0.5, 0.3 * dims.x, 0.0, 100.0, 10.0, 0.0, 3);
  std::mt19937 random(4);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) {
    if (volume.rawValue(i) > 50.0 && uniform(random) < 0.02) volume.setRawValue(i, 300.0 + 700.0 * uniform(random));
  }
  return volume;
}

// The label at index point p of madeLabels: labels 1 and 3 side by side in a slab, label
// 2 a ball in front of them, 0 elsewhere; borders 1|3 and 1|2, 2|3 meet along rays.
inline int madeLabelAt(glm::dvec3 p, glm::ivec3 dims) {
  const glm::dvec3 q = p / glm::dvec3(dims);
  if (glm::length(q - glm::dvec3(0.5, 0.5, 0.75)) < 0.18) return 2;
  if (q.z > 0.2 && q.z < 0.55 && q.y > 0.15 && q.y < 0.85) {
    if (q.x > 0.1 && q.x < 0.5) return 1;
    if (q.x >= 0.5 && q.x < 0.9) return 3;
  }
  return 0;
}

inline Volume madeLabels(glm::ivec3 dims, VoxelType type) {
  Volume volume(dims, type);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        volume.setRawValue(volume.index(x, y, z), madeLabelAt(glm::dvec3(x, y, z) + 0.5, dims));
  return volume;
}

}  // namespace voltra::test
