// The voxel types a Volume holds in memory. Readers convert other file types to these
// (see engine/io); the GPU stores every type as 16-bit unorm or 32-bit float.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace voltra {

enum class VoxelType { kUint8, kUint16, kInt16, kFloat32 };

std::size_t voxelSize(VoxelType type);
std::string_view voxelTypeName(VoxelType type);
std::optional<VoxelType> parseVoxelType(std::string_view name);
bool isInteger(VoxelType type);

}  // namespace voltra
