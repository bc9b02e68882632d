// Voxel types as files store them, and their conversion to the four types a Volume holds:
// uint8, uint16, int16 and float32 are kept; int8 widens to int16 (lossless); uint32,
// int32 and float64 become float32 (the range is kept, precision beyond 24 bits is not).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "volume/volume.hpp"

namespace voltra::io {

enum class SampleType { kUint8, kInt8, kUint16, kInt16, kUint32, kInt32, kFloat32, kFloat64 };

std::string_view sampleTypeName(SampleType type);
std::optional<SampleType> parseSampleType(std::string_view name);  // "uint8", ..., "float64"
std::size_t sampleSize(SampleType type);
VoxelType storageType(SampleType type);
// The in-memory type after a rescale value * slope + intercept (identity keeps the type).
VoxelType storageType(SampleType type, double slope, double intercept);

// Writes `value` as one sample of `type` at `target` (integers rounded and saturated): what a
// text format's number becomes in the bytes a binary one would have held.
void storeSample(double value, SampleType type, std::byte* target);

// True when the sample type is stored exactly as the voxel type (no conversion at all).
bool sameRepresentation(SampleType type, VoxelType voxel);

struct SampleLayout {
  SampleType type = SampleType::kUint8;
  int components = 1;  // interleaved samples per voxel
  int component = 0;   // the one to keep
  bool swapBytes = false;
  double slope = 1.0;  // stored -> value: value = stored * slope + intercept
  double intercept = 0.0;
  std::size_t voxelBytes() const { return sampleSize(type) * std::size_t(components); }
};

// Converts voxels from `source` (whole voxels in `layout`) into `volume` starting at voxel
// `first`, saturating to the volume's type. The span must hold whole voxels and fit.
void convertSamples(std::span<const std::byte> source, const SampleLayout& layout, Volume& volume, std::size_t first);

// For readers that let a library fill the volume's own buffer with file samples: true when
// the buffer can hold `layout`'s samples for every voxel so that convertInPlace() works
// (same type, int8 into int16, 4-byte types into float32; one component, no rescale).
bool convertibleInPlace(const SampleLayout& layout, VoxelType target);
// The buffer holds voxelCount samples of layout.type from its start; widen/convert them.
void convertInPlace(const SampleLayout& layout, Volume& volume);

}  // namespace voltra::io
