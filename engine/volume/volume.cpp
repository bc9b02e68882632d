#include "volume/volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/error.hpp"

namespace voltra {

template <typename T>
T saturateTo(double value) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(value);
  } else {
    if (std::isnan(value)) return T(0);  // an integer has no NaN; casting one is undefined
    const double rounded = std::nearbyint(value);
    return static_cast<T>(
        std::clamp(rounded, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
  }
}
template uint8_t saturateTo<uint8_t>(double);
template uint16_t saturateTo<uint16_t>(double);
template int16_t saturateTo<int16_t>(double);
template float saturateTo<float>(double);

Volume::Volume(glm::ivec3 dims, VoxelType type) : dims_(dims), type_(type) {
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0) {
    fail("volume dimensions must be positive, got ", dims.x, "x", dims.y, "x", dims.z);
  }
  const uint64_t plane = uint64_t(dims.x) * uint64_t(dims.y);  // < 2^62
  const uint64_t limit = (uint64_t(1) << 62) / voxelSize(type);
  if (plane > limit / uint64_t(dims.z))
    fail("volume of ", dims.x, "x", dims.y, "x", dims.z, " voxels is too large to address");
  voxelCount_ = static_cast<std::size_t>(plane * uint64_t(dims.z));
  const uint64_t bytes = voxelCount_ * voxelSize(type);
  try {
    data_.resize(static_cast<std::size_t>(bytes));
  } catch (const std::bad_alloc&) {
    fail("cannot allocate ", static_cast<std::size_t>(bytes) >> 20, " MiB for a ", dims.x, "x", dims.y, "x", dims.z,
         " ", voxelTypeName(type), " volume");
  }
}

Volume Volume::sparse(glm::ivec3 dims, float background) {
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0) {
    fail("volume dimensions must be positive, got ", dims.x, "x", dims.y, "x", dims.z);
  }
  const uint64_t plane = uint64_t(dims.x) * uint64_t(dims.y);  // < 2^62
  if (plane > (uint64_t(1) << 62) / uint64_t(dims.z)) {
    fail("volume of ", dims.x, "x", dims.y, "x", dims.z, " voxels is too large to address");
  }
  SparseBlocks blocks;
  blocks.background = background;
  blocks.grid = (dims + kSparseBlock - 1) / kSparseBlock;
  const std::size_t count = std::size_t(blocks.grid.x) * std::size_t(blocks.grid.y) * std::size_t(blocks.grid.z);
  try {
    blocks.stored.assign(count, -1);
    blocks.constant.assign(count, background);
  } catch (const std::bad_alloc&) {
    fail("cannot allocate the block table of a sparse ", dims.x, "x", dims.y, "x", dims.z, " volume (", count,
         " blocks)");
  }
  return Volume(dims, std::move(blocks));
}

Volume::Volume(glm::ivec3 dims, SparseBlocks blocks)
    : dims_(dims),
      type_(VoxelType::kFloat32),
      voxelCount_(std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z)),
      sparse_(std::move(blocks)) {}

void Volume::requireDense(const char* what) const {
  if (sparse_) fail("Volume::", what, ": a sparse volume has no dense voxel array (a voltra bug; please report it)");
}

std::vector<float>& Volume::storedBlock(glm::ivec3 block) {
  SparseBlocks& s = *sparse_;
  const std::size_t index = s.blockIndex(block);
  if (s.stored[index] < 0) {
    s.stored[index] = int32_t(s.blocks.size());
    s.blocks.emplace_back(std::size_t(kSparseBlock) * kSparseBlock * kSparseBlock, s.constant[index]);
  }
  return s.blocks[std::size_t(s.stored[index])];
}

template <typename F>
void Volume::forEachBlockIn(glm::ivec3 lo, glm::ivec3 hi, F&& f) const {
  const glm::ivec3 first = lo / kSparseBlock;
  const glm::ivec3 last = hi / kSparseBlock;
  for (int bz = first.z; bz <= last.z; ++bz) {
    for (int by = first.y; by <= last.y; ++by) {
      for (int bx = first.x; bx <= last.x; ++bx) {
        const glm::ivec3 b(bx, by, bz);
        f(b, glm::max(lo, b * kSparseBlock), glm::min(hi, b * kSparseBlock + (kSparseBlock - 1)));
      }
    }
  }
}

double Volume::rawValueAt(glm::ivec3 i) const {
  if (!sparse_) return rawValue(index(i.x, i.y, i.z));
  const SparseBlocks& s = *sparse_;
  const glm::ivec3 b = i / kSparseBlock;
  const std::size_t block = s.blockIndex(b);
  if (s.stored[block] < 0) return s.constant[block];
  const glm::ivec3 o = i - b * kSparseBlock;
  return s.blocks[std::size_t(s.stored[block])][SparseBlocks::voxelInBlock(o)];
}

void Volume::readRawBox(glm::ivec3 lo, glm::ivec3 size, std::span<float> out) const {
  const glm::ivec3 hi = lo + size - 1;
  if (glm::any(glm::lessThan(lo, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(hi, dims_)) ||
      out.size() != std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z)) {
    fail("readRawBox: box outside the volume or wrong buffer size");
  }
  auto at = [&](glm::ivec3 i) -> float& {
    const glm::ivec3 o = i - lo;
    return out[std::size_t(o.x) + std::size_t(size.x) * (std::size_t(o.y) + std::size_t(size.y) * std::size_t(o.z))];
  };
  if (!sparse_) {
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) at({x, y, z}) = float(rawValue(index(x, y, z)));
    return;
  }
  const SparseBlocks& s = *sparse_;
  forEachBlockIn(lo, hi, [&](glm::ivec3 b, glm::ivec3 from, glm::ivec3 to) {
    const std::size_t block = s.blockIndex(b);
    const float* values = s.stored[block] < 0 ? nullptr : s.blocks[std::size_t(s.stored[block])].data();
    for (int z = from.z; z <= to.z; ++z) {
      for (int y = from.y; y <= to.y; ++y) {
        for (int x = from.x; x <= to.x; ++x) {
          const glm::ivec3 o = glm::ivec3(x, y, z) - b * kSparseBlock;
          at({x, y, z}) = values ? values[SparseBlocks::voxelInBlock(o)] : s.constant[block];
        }
      }
    }
  });
}

ValueRange Volume::rawRangeOfBox(glm::ivec3 lo, glm::ivec3 hi) const {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  auto add = [&](double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  };
  if (!sparse_) {
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) add(rawValue(index(x, y, z)));
  } else {
    const SparseBlocks& s = *sparse_;
    // Constant blocks first, in a tight loop: in a sparse grid most boxes touch nothing else.
    const glm::ivec3 first = lo / kSparseBlock;
    const glm::ivec3 last = hi / kSparseBlock;
    bool anyStored = false;
    for (int bz = first.z; bz <= last.z; ++bz) {
      for (int by = first.y; by <= last.y; ++by) {
        const std::size_t row = s.blockIndex({0, by, bz});
        for (int bx = first.x; bx <= last.x; ++bx) {
          if (s.stored[row + std::size_t(bx)] < 0) {
            add(s.constant[row + std::size_t(bx)]);
          } else {
            anyStored = true;
          }
        }
      }
    }
    if (!anyStored) {
      if (low > high) low = high = 0.0;
      return {low, high};
    }
    forEachBlockIn(lo, hi, [&](glm::ivec3 b, glm::ivec3 from, glm::ivec3 to) {
      const std::size_t block = s.blockIndex(b);
      if (s.stored[block] < 0) return;  // counted above
      const std::vector<float>& values = s.blocks[std::size_t(s.stored[block])];
      for (int z = from.z; z <= to.z; ++z)
        for (int y = from.y; y <= to.y; ++y)
          for (int x = from.x; x <= to.x; ++x) {
            const glm::ivec3 o = glm::ivec3(x, y, z) - b * kSparseBlock;
            add(values[SparseBlocks::voxelInBlock(o)]);
          }
    });
  }
  if (low > high) low = high = 0.0;
  return {low, high};
}

double Volume::sparseTableBytes(glm::ivec3 dims) {
  const glm::dvec3 blocks = glm::floor((glm::dvec3(dims) + double(kSparseBlock - 1)) / double(kSparseBlock));
  return blocks.x * blocks.y * blocks.z * double(sizeof(int32_t) + sizeof(float));
}

std::size_t Volume::storageBytes() const {
  if (!sparse_) return data_.size();
  const SparseBlocks& s = *sparse_;
  return std::size_t(sparseTableBytes(dims_)) +
         s.blocks.size() * std::size_t(kSparseBlock) * kSparseBlock * kSparseBlock * sizeof(float);
}

void Volume::setSparseValue(glm::ivec3 i, float value) {
  if (!sparse_) fail("Volume::setSparseValue on a dense volume");
  const glm::ivec3 b = i / kSparseBlock;
  const glm::ivec3 o = i - b * kSparseBlock;
  storedBlock(b)[SparseBlocks::voxelInBlock(o)] = value;
  rangeValid_ = false;
}

void Volume::fillSparseBox(glm::ivec3 lo, glm::ivec3 hi, float value) {
  if (!sparse_) fail("Volume::fillSparseBox on a dense volume");
  lo = glm::max(lo, glm::ivec3(0));
  hi = glm::min(hi, dims_);
  if (glm::any(glm::greaterThanEqual(lo, hi))) return;
  SparseBlocks& s = *sparse_;
  forEachBlockIn(lo, hi - 1, [&](glm::ivec3 b, glm::ivec3 from, glm::ivec3 to) {
    const glm::ivec3 blockLo = b * kSparseBlock;
    const glm::ivec3 blockHi = glm::min(blockLo + kSparseBlock, dims_) - 1;
    const std::size_t block = s.blockIndex(b);
    if (from == blockLo && to == blockHi && s.stored[block] < 0) {
      s.constant[block] = value;  // the whole block: it stays a constant
      return;
    }
    std::vector<float>& values = storedBlock(b);
    for (int z = from.z; z <= to.z; ++z)
      for (int y = from.y; y <= to.y; ++y)
        for (int x = from.x; x <= to.x; ++x) {
          const glm::ivec3 o = glm::ivec3(x, y, z) - blockLo;
          values[SparseBlocks::voxelInBlock(o)] = value;
        }
  });
  rangeValid_ = false;
}

double Volume::rawValue(std::size_t i) const {
  switch (type_) {
    case VoxelType::kUint8: return as<uint8_t>()[i];
    case VoxelType::kUint16: return as<uint16_t>()[i];
    case VoxelType::kInt16: return as<int16_t>()[i];
    case VoxelType::kFloat32: return as<float>()[i];
  }
  return 0.0;
}

void Volume::setRawValue(std::size_t i, double value) {
  switch (type_) {
    case VoxelType::kUint8: as<uint8_t>()[i] = saturateTo<uint8_t>(value); break;
    case VoxelType::kUint16: as<uint16_t>()[i] = saturateTo<uint16_t>(value); break;
    case VoxelType::kInt16: as<int16_t>()[i] = saturateTo<int16_t>(value); break;
    case VoxelType::kFloat32: as<float>()[i] = saturateTo<float>(value); break;
  }
}

ValueRange Volume::range() const {
  if (rangeValid_) return range_;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  if (sparse_) {
    forEachValue([&](double v, std::uint64_t) {
      if (!std::isfinite(v)) return;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    });
    if (lo > hi) lo = hi = 0.0;
    range_ = {lo, hi};
    rangeValid_ = true;
    return range_;
  }
  auto scan = [&](auto values) {
#pragma omp parallel for reduction(min : lo) reduction(max : hi)
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double v = values[i];
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  switch (type_) {
    case VoxelType::kUint8: scan(as<uint8_t>()); break;
    case VoxelType::kUint16: scan(as<uint16_t>()); break;
    case VoxelType::kInt16: scan(as<int16_t>()); break;
    case VoxelType::kFloat32: scan(as<float>()); break;
  }
  if (lo > hi) lo = hi = 0.0;  // no finite voxel at all
  range_ = {lo, hi};
  rangeValid_ = true;
  return range_;
}

std::size_t Volume::sanitizeNonFinite() {
  if (type_ != VoxelType::kFloat32) return 0;
  const double replacement = range().min;
  NonFiniteCounts found;
  auto count = [&](double v, std::uint64_t n) {
    if (std::isnan(v)) found.nan += n;
    if (std::isinf(v)) (v > 0.0 ? found.positiveInfinity : found.negativeInfinity) += n;
  };
  if (sparse_) {
    forEachValue(count);
    for (float& c : sparse_->constant) c = std::isfinite(c) ? c : float(replacement);
    for (auto& block : sparse_->blocks) {
      for (float& v : block) v = std::isfinite(v) ? v : float(replacement);
    }
  } else {
    for (float& v : as<float>()) {
      if (std::isfinite(v)) continue;
      count(v, 1);
      v = static_cast<float>(replacement);
    }
  }
  // The range stays: non-finite values never counted in it.
  rangeValid_ = true;
  nonFinite_.nan += found.nan;
  nonFinite_.positiveInfinity += found.positiveInfinity;
  nonFinite_.negativeInfinity += found.negativeInfinity;
  return std::size_t(found.total());
}

double Volume::storageScale() const {
  switch (type_) {
    case VoxelType::kUint8: return 255.0;
    case VoxelType::kUint16:
    case VoxelType::kInt16: return 65535.0;
    case VoxelType::kFloat32: {
      const auto r = range();
      return r.max > r.min ? r.max - r.min : 1.0;
    }
  }
  return 1.0;
}

double Volume::storageOffset() const {
  switch (type_) {
    case VoxelType::kUint8:
    case VoxelType::kUint16: return 0.0;
    case VoxelType::kInt16: return -32768.0;
    case VoxelType::kFloat32: return range().min;
  }
  return 0.0;
}

glm::dmat3 Volume::indexToWorld() const {
  return direction * glm::dmat3(glm::dvec3(spacing.x, 0, 0), glm::dvec3(0, spacing.y, 0), glm::dvec3(0, 0, spacing.z));
}

double Volume::voxelUnit() const {
  const glm::dmat3 a = indexToWorld();
  return std::min({glm::length(a[0]), glm::length(a[1]), glm::length(a[2])});
}

}  // namespace voltra
