// Reconstruction on the CPU in double precision: the C++ twin of what the GPU reads
// from the brick atlas (shaders/lib/brick_sampling.glsl + the sampler) and of
// shaders/lib/gradient.glsl. It works on the whole volume, never on bricks, so a
// mismatch in the bricking (aprons, slots, page table) shows up as an image difference.
//   trilinear: seed 004 eq. 4.3 on voxel centres i + 0.5, indices clamped to the volume
//   nearest:   the voxel containing p (eq. 4.2 in cell coordinates)
//   stored gradient (derivative first): interpolated central differences at voxels
//   on-the-fly gradient (interpolation first): central differences of the reconstruction
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra::reference {

class VolumeSampler {
 public:
  VolumeSampler(const Volume& volume, Interpolation interpolation, GradientMethod gradient);

  double value(glm::dvec3 p) const;         // storage value
  glm::dvec3 gradient(glm::dvec3 p) const;  // storage units per voxel
  // Pre-classification: (c alpha, alpha) classified per voxel, then interpolated.
  glm::dvec4 classified(glm::dvec3 p, const TransferLut& lut, const WindowMap& window) const;

  double voxel(glm::ivec3 i) const { return storage_[index(clampIndex(i))]; }
  glm::dvec3 voxelGradient(glm::ivec3 i) const;

 private:
  glm::ivec3 clampIndex(glm::ivec3 i) const { return glm::clamp(i, glm::ivec3(0), dims_ - 1); }
  std::size_t index(glm::ivec3 i) const {
    return std::size_t(i.x) + std::size_t(dims_.x) * (std::size_t(i.y) + std::size_t(dims_.y) * i.z);
  }
  template <typename T, typename VoxelFn>
  T reconstruct(glm::dvec3 p, VoxelFn voxelAt) const;

  glm::ivec3 dims_;
  Interpolation interpolation_;
  GradientMethod gradient_;
  std::vector<double> storage_;
};

}  // namespace voltra::reference
