#include "gpu/specialization_constants.hpp"

#include <cstring>

namespace voltra::gpu {

void SpecializationConstants::setUint(uint32_t id, uint32_t value) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].constantID == id) {
      data_[i] = value;
      return;
    }
  }
  entries_.push_back({.constantID = id, .offset = static_cast<uint32_t>(data_.size() * 4), .size = 4});
  data_.push_back(value);
}

void SpecializationConstants::setInt(uint32_t id, int32_t value) { setUint(id, static_cast<uint32_t>(value)); }

void SpecializationConstants::setFloat(uint32_t id, float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, 4);
  setUint(id, bits);
}

vk::SpecializationInfo SpecializationConstants::info() const {
  return {.mapEntryCount = static_cast<uint32_t>(entries_.size()),
          .pMapEntries = entries_.data(),
          .dataSize = data_.size() * 4,
          .pData = data_.data()};
}

}  // namespace voltra::gpu
