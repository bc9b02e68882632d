// A small device-memory allocator: few, large vkAllocateMemory blocks per memory type,
// sub-allocated first-fit with coalescing; large requests get a block of their own.
// Buffers and optimally tiled images never share a block, so bufferImageGranularity
// cannot bite. Allocation is the RAII owner of one range; destroying it frees the range.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

enum class MemoryUsage {
  kDeviceLocal,  // sampled and written by shaders; filled through staging
  kUpload,       // host writes, device reads (staging, uniforms)
  kReadback,     // device writes, host reads
};

enum class ResourceTiling { kLinear, kOptimal };

struct MemoryBlock;

class Allocation {
 public:
  Allocation() = default;
  Allocation(Allocation&& other) noexcept;
  Allocation& operator=(Allocation&& other) noexcept;
  Allocation(const Allocation&) = delete;
  Allocation& operator=(const Allocation&) = delete;
  ~Allocation();

  vk::DeviceMemory memory() const;
  vk::DeviceSize offset() const { return offset_; }
  vk::DeviceSize size() const { return size_; }
  std::byte* mapped() const;  // null unless host-visible

 private:
  friend class MemoryAllocator;
  Allocation(MemoryBlock* block, vk::DeviceSize offset, vk::DeviceSize size)
      : block_(block), offset_(offset), size_(size) {}
  void release();

  MemoryBlock* block_ = nullptr;
  vk::DeviceSize offset_ = 0;
  vk::DeviceSize size_ = 0;
};

struct AllocatorStatistics {
  vk::DeviceSize blockBytes = 0;  // device memory held in blocks
  vk::DeviceSize usedBytes = 0;   // of that, handed out
  std::size_t blockCount = 0;
};

class MemoryAllocator {
 public:
  static constexpr vk::DeviceSize kDefaultBlockSize = 64ull << 20;

  MemoryAllocator(const vk::raii::Device& device, const vk::raii::PhysicalDevice& physicalDevice,
                  vk::DeviceSize maxAllocationSize, vk::DeviceSize blockSize = kDefaultBlockSize);
  ~MemoryAllocator();

  // `what` names the resource in the error when memory runs out or a limit is exceeded.
  Allocation allocate(const vk::MemoryRequirements& requirements, MemoryUsage usage, ResourceTiling tiling,
                      const std::string& what);
  AllocatorStatistics statistics() const;

 private:
  uint32_t chooseMemoryType(uint32_t typeBits, MemoryUsage usage, const std::string& what) const;
  MemoryBlock& createBlock(uint32_t memoryType, ResourceTiling tiling, vk::DeviceSize size, bool dedicated,
                           const std::string& what);
  void releaseEmptyBlocks();

  const vk::raii::Device& device_;
  vk::PhysicalDeviceMemoryProperties memoryProperties_;
  vk::DeviceSize maxAllocationSize_;
  vk::DeviceSize blockSize_;
  std::vector<std::unique_ptr<MemoryBlock>> blocks_;
  friend class Allocation;
};

}  // namespace voltra::gpu
