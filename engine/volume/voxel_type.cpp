#include "volume/voxel_type.hpp"

namespace voltra {

std::size_t voxelSize(VoxelType type) {
  switch (type) {
    case VoxelType::kUint8: return 1;
    case VoxelType::kUint16:
    case VoxelType::kInt16: return 2;
    case VoxelType::kFloat32: return 4;
  }
  return 0;
}

std::string_view voxelTypeName(VoxelType type) {
  switch (type) {
    case VoxelType::kUint8: return "uint8";
    case VoxelType::kUint16: return "uint16";
    case VoxelType::kInt16: return "int16";
    case VoxelType::kFloat32: return "float32";
  }
  return "?";
}

std::optional<VoxelType> parseVoxelType(std::string_view name) {
  for (VoxelType type : {VoxelType::kUint8, VoxelType::kUint16, VoxelType::kInt16, VoxelType::kFloat32}) {
    if (name == voxelTypeName(type)) return type;
  }
  return std::nullopt;
}

bool isInteger(VoxelType type) { return type != VoxelType::kFloat32; }

}  // namespace voltra
