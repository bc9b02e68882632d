// A scalar volume in memory and its geometry.
// Conventions (README "Coordinates"): voxel (i, j, k) is the cell [i, i+1) x [j, j+1) x
// [k, k+1) of index space, sampled at its centre (i + 0.5, ...). World position of index
// point p is origin + direction * (p * spacing): `origin` is the corner of voxel 0, and
// the box is [0, dims] in index space. Data is x fastest, then y, then z.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "volume/voxel_type.hpp"

namespace voltra {

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

template <typename T>
T saturateTo(double value);

class Volume {
 public:
  Volume(glm::ivec3 dims, VoxelType type);

  glm::ivec3 dims() const { return dims_; }
  VoxelType type() const { return type_; }
  std::size_t voxelCount() const { return voxelCount_; }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) + static_cast<std::size_t>(dims_.x) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims_.y) * static_cast<std::size_t>(z));
  }

  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
  glm::dmat3 direction{1.0};  // columns: world directions of the index axes (orthonormal or sheared)

  // Mutable access forgets the cached range; do not call range() while writing.
  std::span<std::byte> bytes() {
    rangeValid_ = false;
    return data_;
  }
  std::span<const std::byte> bytes() const { return data_; }
  template <typename T>
  std::span<T> as() {
    rangeValid_ = false;
    return {reinterpret_cast<T*>(data_.data()), voxelCount_};
  }
  template <typename T>
  std::span<const T> as() const { return {reinterpret_cast<const T*>(data_.data()), voxelCount_}; }

  double rawValue(std::size_t i) const;
  // Rounds and saturates for integer types. Not thread-safe: parallel writers use as<T>()
  // with saturateTo<T>().
  void setRawValue(std::size_t i, double value);

  // Finite value range, computed once and kept up to date by sanitize().
  ValueRange range() const;

  // Replaces NaN and +-Inf (float volumes) by the minimum finite value, so they are
  // treated as empty under the usual transfer functions and never reach the GPU.
  // Returns how many voxels were replaced.
  std::size_t sanitizeNonFinite();

  // Raw value -> storage value in [0, 1] (what the GPU atlas holds): integer types map
  // their full type range, float32 maps range() linearly. raw = offset + s * scale.
  double storageScale() const;
  double storageOffset() const;
  double storageValue(std::size_t i) const { return (rawValue(i) - storageOffset()) / storageScale(); }

  // The 3x3 matrix A = direction * diag(spacing): index vectors -> world vectors.
  glm::dmat3 indexToWorld() const;

  // Calls f(span<const T> voxels) with the volume's typed data, for hot loops that must
  // not switch on the type per voxel.
  template <typename F>
  decltype(auto) visit(F&& f) const {
    switch (type_) {
      case VoxelType::kUint8: return f(as<uint8_t>());
      case VoxelType::kUint16: return f(as<uint16_t>());
      case VoxelType::kInt16: return f(as<int16_t>());
      case VoxelType::kFloat32: break;
    }
    return f(as<float>());
  }
  // World length of one voxel, the unit of step sizes and of opacity: the shortest voxel
  // edge, so that anisotropic volumes are sampled at least at their finest resolution.
  double voxelUnit() const;

 private:
  glm::ivec3 dims_;
  VoxelType type_;
  std::size_t voxelCount_;
  std::vector<std::byte> data_;
  mutable bool rangeValid_ = false;
  mutable ValueRange range_;
};

}  // namespace voltra
