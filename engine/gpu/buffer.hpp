// A buffer and its memory, owned together. Host-visible buffers stay mapped.
#pragma once

#include <cstring>
#include <span>
#include <string>

#include "gpu/allocator.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class Buffer {
 public:
  Buffer(Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage, MemoryUsage memoryUsage,
         const std::string& name);

  vk::Buffer handle() const { return *buffer_; }
  vk::DeviceSize size() const { return size_; }
  const std::string& name() const { return name_; }

  // Host view of a mapped buffer; throws for device-local memory the host cannot see.
  std::span<std::byte> mapped();
  template <typename T>
  void write(std::span<const T> values, vk::DeviceSize byteOffset = 0) {
    auto target = mapped();
    std::memcpy(target.data() + byteOffset, values.data(), values.size_bytes());
  }

 private:
  std::string name_;
  vk::DeviceSize size_;
  // Declared before the buffer so that the buffer is destroyed first.
  Allocation allocation_;
  vk::raii::Buffer buffer_{nullptr};
};

}  // namespace voltra::gpu
