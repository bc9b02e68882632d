// A scalar volume in memory and its geometry.
// Conventions (README "Coordinates"): voxel (i, j, k) is the cell [i, i+1) x [j, j+1) x
// [k, k+1) of index space, sampled at its centre (i + 0.5, ...). World position of index
// point p is origin + direction * (p * spacing): `origin` is the corner of voxel 0, and
// the box is [0, dims] in index space. Data is x fastest, then y, then z.
// Storage is dense (every voxel in one array) or sparse (float32 only, for sparse grids
// such as OpenVDB's: blocks of kSparseBlock^3 voxels, each a single constant until one of
// its voxels is written). The typed dense accessors (as, bytes, visit, rawValue(i)) fail on
// a sparse volume; the accessors by voxel, by box and by value below serve both.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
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
  static constexpr int kSparseBlock = 8;  // OpenVDB's leaf size

  Volume(glm::ivec3 dims, VoxelType type);
  // A sparse float32 volume whose every voxel is `background`.
  static Volume sparse(glm::ivec3 dims, float background);

  glm::ivec3 dims() const { return dims_; }
  VoxelType type() const { return type_; }
  std::size_t voxelCount() const { return voxelCount_; }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(dims_.x) *
               (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims_.y) * static_cast<std::size_t>(z));
  }
  // The grid coordinates of the voxel at `index` of a grid of `dims` (index()'s inverse).
  static glm::ivec3 gridOf(std::size_t index, glm::ivec3 dims) {
    const std::size_t row = index / static_cast<std::size_t>(dims.x);
    return {static_cast<int>(index % static_cast<std::size_t>(dims.x)),
            static_cast<int>(row % static_cast<std::size_t>(dims.y)),
            static_cast<int>(row / static_cast<std::size_t>(dims.y))};
  }

  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
  glm::dmat3 direction{1.0};  // columns: world directions of the index axes (orthonormal or sheared)

  bool isSparse() const { return sparse_.has_value(); }

  // Dense storage only. Mutable access forgets the cached range; do not call range() while writing.
  std::span<std::byte> bytes() {
    requireDense("bytes");
    rangeValid_ = false;
    return data_;
  }
  std::span<const std::byte> bytes() const {
    requireDense("bytes");
    return data_;
  }
  template <typename T>
  std::span<T> as() {
    requireDense("as");
    rangeValid_ = false;
    return {reinterpret_cast<T*>(data_.data()), voxelCount_};
  }
  template <typename T>
  std::span<const T> as() const {
    requireDense("as");
    return {reinterpret_cast<const T*>(data_.data()), voxelCount_};
  }

  // Any storage. `i` inside the volume.
  double rawValueAt(glm::ivec3 i) const;
  double storageValueAt(glm::ivec3 i) const { return (rawValueAt(i) - storageOffset()) / storageScale(); }
  // Raw values of the box [lo, lo + size), inside the volume, as float, x fastest.
  void readRawBox(glm::ivec3 lo, glm::ivec3 size, std::span<float> out) const;
  // Finite raw range of the box [lo, hi] (inclusive), inside the volume.
  ValueRange rawRangeOfBox(glm::ivec3 lo, glm::ivec3 hi) const;
  // Calls f(value, count) for the voxels' raw values: each voxel once (dense), or each
  // stored voxel once and each constant block once with its voxel count (sparse).
  template <typename F>
  void forEachValue(F&& f) const;
  // Bytes held for voxel values (a sparse volume: its stored blocks and block table).
  std::size_t storageBytes() const;

  // Sparse storage only, not thread-safe.
  void setSparseValue(glm::ivec3 i, float value);
  // Sets the voxels of [lo, hi) (clamped to the volume): whole blocks become constants.
  void fillSparseBox(glm::ivec3 lo, glm::ivec3 hi, float value);
  std::size_t storedBlockCount() const { return sparse_ ? sparse_->blocks.size() : 0; }
  // The value a sparse volume was created with (its inactive space); none when dense.
  // Bytes of the block table of a sparse volume of `dims` (what it costs before any voxel is
  // stored); a double, since the block count of a huge box overflows 64 bits.
  static double sparseTableBytes(glm::ivec3 dims);
  std::optional<float> sparseBackground() const {
    return sparse_ ? std::optional<float>(sparse_->background) : std::nullopt;
  }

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
  // What sanitizeNonFinite replaced, by kind: a volume with no finite voxel is named by
  // them ("constant (NaN)"), not by the 0 that replaced them.
  struct NonFiniteCounts {
    std::uint64_t nan = 0, positiveInfinity = 0, negativeInfinity = 0;
    std::uint64_t total() const { return nan + positiveInfinity + negativeInfinity; }
  };
  const NonFiniteCounts& nonFiniteReplaced() const { return nonFinite_; }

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
    requireDense("visit");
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
  struct SparseBlocks {
    glm::ivec3 grid{0};  // blocks per axis
    float background = 0.0f;
    std::vector<int32_t> stored;             // per block: index into `blocks`, or -1 (constant)
    std::vector<float> constant;             // per block: its value while not stored
    std::vector<std::vector<float>> blocks;  // kSparseBlock^3 values each, x fastest
    std::size_t blockIndex(glm::ivec3 b) const {
      return std::size_t(b.x) + std::size_t(grid.x) * (std::size_t(b.y) + std::size_t(grid.y) * std::size_t(b.z));
    }
    // Index of the voxel at offset o (each in [0, kSparseBlock)) inside a stored block.
    static std::size_t voxelInBlock(glm::ivec3 o) {
      return std::size_t(o.x) + kSparseBlock * (std::size_t(o.y) + kSparseBlock * std::size_t(o.z));
    }
  };

  Volume(glm::ivec3 dims, SparseBlocks blocks);
  void requireDense(const char* what) const;
  std::vector<float>& storedBlock(glm::ivec3 block);
  // Calls f(blockCoord, lo, hi) for the blocks meeting [lo, hi] (inclusive voxel box), with
  // the part of the box inside each block.
  template <typename F>
  void forEachBlockIn(glm::ivec3 lo, glm::ivec3 hi, F&& f) const;

  glm::ivec3 dims_;
  VoxelType type_;
  std::size_t voxelCount_;
  std::vector<std::byte> data_;
  std::optional<SparseBlocks> sparse_;
  mutable bool rangeValid_ = false;
  mutable ValueRange range_;
  NonFiniteCounts nonFinite_;
};

template <typename F>
void Volume::forEachValue(F&& f) const {
  if (!sparse_) {
    visit([&](auto values) {
      for (const auto v : values) f(double(v), std::uint64_t(1));
    });
    return;
  }
  const SparseBlocks& s = *sparse_;
  for (int bz = 0; bz < s.grid.z; ++bz) {
    for (int by = 0; by < s.grid.y; ++by) {
      for (int bx = 0; bx < s.grid.x; ++bx) {
        const glm::ivec3 b(bx, by, bz);
        const glm::ivec3 lo = b * kSparseBlock;
        const glm::ivec3 hi = glm::min(lo + kSparseBlock, dims_);  // exclusive
        const std::size_t index = s.blockIndex(b);
        if (s.stored[index] < 0) {
          const glm::ivec3 extent = hi - lo;
          f(double(s.constant[index]), std::uint64_t(extent.x) * std::uint64_t(extent.y) * std::uint64_t(extent.z));
          continue;
        }
        const std::vector<float>& values = s.blocks[std::size_t(s.stored[index])];
        for (int z = lo.z; z < hi.z; ++z) {
          for (int y = lo.y; y < hi.y; ++y) {
            for (int x = lo.x; x < hi.x; ++x) {
              f(double(values[SparseBlocks::voxelInBlock(glm::ivec3(x, y, z) - lo)]), std::uint64_t(1));
            }
          }
        }
      }
    }
  }
}

}  // namespace voltra
