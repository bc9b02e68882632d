#include "io/sample_type.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/error.hpp"

namespace voltra::io {
namespace {

constexpr SampleType kAllTypes[] = {SampleType::kUint8,   SampleType::kInt8,   SampleType::kUint16,
                                    SampleType::kInt16,   SampleType::kUint32, SampleType::kInt32,
                                    SampleType::kFloat32, SampleType::kFloat64};

template <typename T>
T loadSample(const std::byte* p, bool swap) {
  T value;
  if (!swap || sizeof(T) == 1) {
    std::memcpy(&value, p, sizeof(T));
  } else {
    std::byte reversed[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) reversed[i] = p[sizeof(T) - 1 - i];
    std::memcpy(&value, reversed, sizeof(T));
  }
  return value;
}

template <typename Out>
Out toStorage(double value) {
  if constexpr (std::is_floating_point_v<Out>) {
    return static_cast<Out>(value);  // NaN and Inf pass through to sanitizeNonFinite()
  } else {
    if (std::isnan(value)) return Out(0);
    return saturateTo<Out>(value);
  }
}

template <typename In, typename Out>
void convertRun(const std::byte* source, std::size_t count, const SampleLayout& layout, Out* out) {
  const std::size_t stride = layout.voxelBytes();
  const std::size_t offset = sizeof(In) * std::size_t(layout.component);
  const bool identity = layout.slope == 1.0 && layout.intercept == 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const In stored = loadSample<In>(source + i * stride + offset, layout.swapBytes);
    if constexpr (std::is_same_v<In, Out>) {
      if (identity) {
        out[i] = stored;
        continue;
      }
    }
    const double value = identity ? double(stored) : double(stored) * layout.slope + layout.intercept;
    out[i] = toStorage<Out>(value);
  }
}

template <typename Out>
void convertTo(const std::byte* source, std::size_t count, const SampleLayout& layout, Out* out) {
  switch (layout.type) {
    case SampleType::kUint8: return convertRun<uint8_t>(source, count, layout, out);
    case SampleType::kInt8: return convertRun<int8_t>(source, count, layout, out);
    case SampleType::kUint16: return convertRun<uint16_t>(source, count, layout, out);
    case SampleType::kInt16: return convertRun<int16_t>(source, count, layout, out);
    case SampleType::kUint32: return convertRun<uint32_t>(source, count, layout, out);
    case SampleType::kInt32: return convertRun<int32_t>(source, count, layout, out);
    case SampleType::kFloat32: return convertRun<float>(source, count, layout, out);
    case SampleType::kFloat64: return convertRun<double>(source, count, layout, out);
  }
}

// 4-byte integers to float32 in the same bytes (memcpy: no type punning through pointers).
template <typename T>
void toFloatInPlace(std::byte* data, std::size_t count) {
  static_assert(sizeof(T) == sizeof(float));
  for (std::size_t i = 0; i < count; ++i) {
    T value;
    std::memcpy(&value, data + 4 * i, 4);
    const float f = static_cast<float>(value);
    std::memcpy(data + 4 * i, &f, 4);
  }
}

void swapInPlace(std::byte* data, std::size_t count, std::size_t size) {
  if (size == 1) return;
  for (std::size_t i = 0; i < count; ++i) std::reverse(data + i * size, data + (i + 1) * size);
}

}  // namespace

std::string_view sampleTypeName(SampleType type) {
  switch (type) {
    case SampleType::kUint8: return "uint8";
    case SampleType::kInt8: return "int8";
    case SampleType::kUint16: return "uint16";
    case SampleType::kInt16: return "int16";
    case SampleType::kUint32: return "uint32";
    case SampleType::kInt32: return "int32";
    case SampleType::kFloat32: return "float32";
    case SampleType::kFloat64: return "float64";
  }
  return "?";
}

std::optional<SampleType> parseSampleType(std::string_view name) {
  for (SampleType type : kAllTypes) {
    if (name == sampleTypeName(type)) return type;
  }
  return std::nullopt;
}

std::size_t sampleSize(SampleType type) {
  switch (type) {
    case SampleType::kUint8:
    case SampleType::kInt8: return 1;
    case SampleType::kUint16:
    case SampleType::kInt16: return 2;
    case SampleType::kUint32:
    case SampleType::kInt32:
    case SampleType::kFloat32: return 4;
    case SampleType::kFloat64: return 8;
  }
  return 1;
}

VoxelType storageType(SampleType type) {
  switch (type) {
    case SampleType::kUint8: return VoxelType::kUint8;
    case SampleType::kUint16: return VoxelType::kUint16;
    case SampleType::kInt8:
    case SampleType::kInt16: return VoxelType::kInt16;
    default: return VoxelType::kFloat32;
  }
}

VoxelType storageType(SampleType type, double slope, double intercept) {
  // A real rescale (CT slope/intercept) gives values no integer type is guaranteed to hold.
  return slope == 1.0 && intercept == 0.0 ? storageType(type) : VoxelType::kFloat32;
}

void storeSample(double value, SampleType type, std::byte* target) {
  auto put = [target](auto v) { std::memcpy(target, &v, sizeof(v)); };
  switch (type) {
    case SampleType::kUint8: return put(saturateTo<uint8_t>(value));
    case SampleType::kInt8: return put(int8_t(std::clamp(std::nearbyint(value), -128.0, 127.0)));
    case SampleType::kUint16: return put(saturateTo<uint16_t>(value));
    case SampleType::kInt16: return put(saturateTo<int16_t>(value));
    case SampleType::kUint32: return put(uint32_t(std::clamp(std::nearbyint(value), 0.0, 4294967295.0)));
    case SampleType::kInt32: return put(int32_t(std::clamp(std::nearbyint(value), -2147483648.0, 2147483647.0)));
    case SampleType::kFloat32: return put(float(value));
    case SampleType::kFloat64: return put(value);
  }
}

bool sameRepresentation(SampleType type, VoxelType voxel) {
  switch (type) {
    case SampleType::kUint8: return voxel == VoxelType::kUint8;
    case SampleType::kUint16: return voxel == VoxelType::kUint16;
    case SampleType::kInt16: return voxel == VoxelType::kInt16;
    case SampleType::kFloat32: return voxel == VoxelType::kFloat32;
    default: return false;
  }
}

void convertSamples(std::span<const std::byte> source, const SampleLayout& layout, Volume& volume, std::size_t first) {
  const std::size_t stride = layout.voxelBytes();
  if (layout.component < 0 || layout.component >= layout.components) {
    fail("internal: component ", layout.component, " of ", layout.components);
  }
  const std::size_t count = source.size() / stride;
  if (count * stride != source.size() || first > volume.voxelCount() || count > volume.voxelCount() - first) {
    fail("internal: ", source.size(), " bytes of samples do not fit the volume at voxel ", first);
  }
  switch (volume.type()) {
    case VoxelType::kUint8: return convertTo(source.data(), count, layout, volume.as<uint8_t>().data() + first);
    case VoxelType::kUint16: return convertTo(source.data(), count, layout, volume.as<uint16_t>().data() + first);
    case VoxelType::kInt16: return convertTo(source.data(), count, layout, volume.as<int16_t>().data() + first);
    case VoxelType::kFloat32: return convertTo(source.data(), count, layout, volume.as<float>().data() + first);
  }
}

bool convertibleInPlace(const SampleLayout& layout, VoxelType target) {
  if (layout.components != 1 || layout.slope != 1.0 || layout.intercept != 0.0) return false;
  if (storageType(layout.type) != target) return false;
  return sampleSize(layout.type) <= voxelSize(target);
}

void convertInPlace(const SampleLayout& layout, Volume& volume) {
  if (!convertibleInPlace(layout, volume.type()))
    fail("internal: ", sampleTypeName(layout.type), " cannot convert in place");
  std::byte* data = volume.bytes().data();
  const std::size_t n = volume.voxelCount();
  if (layout.swapBytes) swapInPlace(data, n, sampleSize(layout.type));
  switch (layout.type) {
    case SampleType::kInt8: {
      // Widening: walk backwards so no sample is overwritten before it is read.
      auto* out = reinterpret_cast<int16_t*>(data);
      const auto* in = reinterpret_cast<const int8_t*>(data);
      for (std::size_t i = n; i-- > 0;) out[i] = in[i];
      break;
    }
    case SampleType::kUint32: toFloatInPlace<uint32_t>(data, n); break;
    case SampleType::kInt32: toFloatInPlace<int32_t>(data, n); break;
    default: break;  // same type: nothing to do
  }
}

}  // namespace voltra::io
