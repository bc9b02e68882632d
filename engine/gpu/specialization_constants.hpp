// Specialization constants of one shader stage: ids and 32-bit values, folded by the
// driver before it compiles, so code a variant does not use is not in its pipeline.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class SpecializationConstants {
 public:
  void setUint(uint32_t id, uint32_t value);
  void setInt(uint32_t id, int32_t value);
  void setFloat(uint32_t id, float value);
  void setBool(uint32_t id, bool value) { setUint(id, value ? VK_TRUE : VK_FALSE); }
  // Valid while this object lives and is not changed.
  vk::SpecializationInfo info() const;

 private:
  std::vector<vk::SpecializationMapEntry> entries_;
  std::vector<uint32_t> data_;
};

}  // namespace voltra::gpu
