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
    return static_cast<T>(std::clamp(rounded, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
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
  if (plane > limit / uint64_t(dims.z)) fail("volume of ", dims.x, "x", dims.y, "x", dims.z, " voxels is too large to address");
  voxelCount_ = static_cast<std::size_t>(plane * uint64_t(dims.z));
  const uint64_t bytes = voxelCount_ * voxelSize(type);
  try {
    data_.resize(static_cast<std::size_t>(bytes));
  } catch (const std::bad_alloc&) {
    fail("cannot allocate ", static_cast<std::size_t>(bytes) >> 20, " MiB for a ", dims.x, "x", dims.y, "x", dims.z, " ",
         voxelTypeName(type), " volume");
  }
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
  std::size_t replaced = 0;
  auto values = as<float>();
  for (float& v : values) {
    if (!std::isfinite(v)) {
      v = static_cast<float>(replacement);
      ++replaced;
    }
  }
  return replaced;
}

double Volume::storageScale() const {
  switch (type_) {
    case VoxelType::kUint8: return 255.0;
    case VoxelType::kUint16: case VoxelType::kInt16: return 65535.0;
    case VoxelType::kFloat32: {
      const auto r = range();
      return r.max > r.min ? r.max - r.min : 1.0;
    }
  }
  return 1.0;
}

double Volume::storageOffset() const {
  switch (type_) {
    case VoxelType::kUint8: case VoxelType::kUint16: return 0.0;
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
