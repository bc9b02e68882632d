#include "gpu/allocator.hpp"

#include <algorithm>
#include <cstdint>

#include <sys/mman.h>
#include <optional>

#include "core/error.hpp"

namespace voltra::gpu {
namespace {

// On drivers whose device memory is host memory (lavapipe), first touches of fresh
// memory dominate uploads: measured 350-600 MB/s in 4 KiB page faults on a VM. Asking for
// transparent huge pages on the mapped block cuts the fault count 512-fold where the
// kernel allows it (THP "madvise" mode); elsewhere it is a no-op.
void adviseHugePages(std::byte* data, vk::DeviceSize size) {
#ifdef MADV_HUGEPAGE
  constexpr uintptr_t kHugePage = 2u << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + size) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)size;
#endif
}

}  // namespace

// One vkDeviceMemory and the free ranges inside it (offset -> size, coalesced on free).
struct MemoryBlock {
  MemoryAllocator* owner = nullptr;
  vk::raii::DeviceMemory memory{nullptr};
  vk::DeviceSize size = 0;
  uint32_t memoryType = 0;
  ResourceTiling tiling = ResourceTiling::kLinear;
  bool dedicated = false;
  std::byte* mapped = nullptr;
  std::map<vk::DeviceSize, vk::DeviceSize> freeRanges;
  vk::DeviceSize used = 0;

  // First fit honouring alignment; returns the offset or size (meaning: no room).
  vk::DeviceSize take(vk::DeviceSize bytes, vk::DeviceSize alignment) {
    for (auto it = freeRanges.begin(); it != freeRanges.end(); ++it) {
      const vk::DeviceSize start = (it->first + alignment - 1) / alignment * alignment;
      const vk::DeviceSize end = it->first + it->second;
      if (start + bytes > end) continue;
      const vk::DeviceSize rangeStart = it->first;
      freeRanges.erase(it);
      if (start > rangeStart) freeRanges.emplace(rangeStart, start - rangeStart);
      if (start + bytes < end) freeRanges.emplace(start + bytes, end - start - bytes);
      used += bytes;
      return start;
    }
    return size;
  }

  void give(vk::DeviceSize offset, vk::DeviceSize bytes) {
    used -= bytes;
    auto [it, inserted] = freeRanges.emplace(offset, bytes);
    if (auto next = std::next(it); next != freeRanges.end() && it->first + it->second == next->first) {
      it->second += next->second;
      freeRanges.erase(next);
    }
    if (it != freeRanges.begin()) {
      auto previous = std::prev(it);
      if (previous->first + previous->second == it->first) {
        previous->second += it->second;
        freeRanges.erase(it);
      }
    }
  }
};

Allocation::Allocation(Allocation&& other) noexcept
    : block_(std::exchange(other.block_, nullptr)), offset_(other.offset_), size_(other.size_) {}

Allocation& Allocation::operator=(Allocation&& other) noexcept {
  if (this != &other) {
    release();
    block_ = std::exchange(other.block_, nullptr);
    offset_ = other.offset_;
    size_ = other.size_;
  }
  return *this;
}

Allocation::~Allocation() { release(); }

void Allocation::release() {
  if (!block_) return;
  MemoryBlock* block = std::exchange(block_, nullptr);
  block->give(offset_, size_);
  if (block->used == 0) block->owner->releaseEmptyBlocks();
}

vk::DeviceMemory Allocation::memory() const { return block_ ? *block_->memory : vk::DeviceMemory{}; }

std::byte* Allocation::mapped() const { return block_ && block_->mapped ? block_->mapped + offset_ : nullptr; }

MemoryAllocator::MemoryAllocator(const vk::raii::Device& device, const vk::raii::PhysicalDevice& physicalDevice,
                                 vk::DeviceSize maxAllocationSize, vk::DeviceSize blockSize)
    : device_(device),
      memoryProperties_(physicalDevice.getMemoryProperties()),
      maxAllocationSize_(maxAllocationSize),
      blockSize_(std::min(blockSize, maxAllocationSize)) {}

MemoryAllocator::~MemoryAllocator() = default;

uint32_t MemoryAllocator::chooseMemoryType(uint32_t typeBits, MemoryUsage usage, const std::string& what) const {
  using F = vk::MemoryPropertyFlagBits;
  vk::MemoryPropertyFlags required;
  vk::MemoryPropertyFlags preferred;
  switch (usage) {
    case MemoryUsage::kDeviceLocal: preferred = F::eDeviceLocal; break;
    case MemoryUsage::kUpload: required = F::eHostVisible | F::eHostCoherent; break;
    case MemoryUsage::kReadback:
      required = F::eHostVisible | F::eHostCoherent;
      preferred = F::eHostCached;
      break;
  }
  std::optional<uint32_t> fallback;
  for (uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const auto flags = memoryProperties_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  if (!fallback) fail("no memory type for ", what, " (type bits 0x", std::hex, typeBits, ")");
  return *fallback;
}

MemoryBlock& MemoryAllocator::createBlock(uint32_t memoryType, ResourceTiling tiling, vk::DeviceSize size,
                                          bool dedicated, const std::string& what) {
  auto block = std::make_unique<MemoryBlock>();
  block->owner = this;
  block->size = size;
  block->memoryType = memoryType;
  block->tiling = tiling;
  block->dedicated = dedicated;
  try {
    block->memory =
        vk::raii::DeviceMemory(device_, vk::MemoryAllocateInfo{.allocationSize = size, .memoryTypeIndex = memoryType});
  } catch (const vk::SystemError& error) {
    fail("cannot allocate ", size >> 20, " MiB of device memory for ", what, ": ", error.what());
  }
  if (memoryProperties_.memoryTypes[memoryType].propertyFlags & vk::MemoryPropertyFlagBits::eHostVisible) {
    block->mapped = static_cast<std::byte*>(block->memory.mapMemory(0, VK_WHOLE_SIZE));
    adviseHugePages(block->mapped, size);
  }
  block->freeRanges.emplace(0, size);
  blocks_.push_back(std::move(block));
  return *blocks_.back();
}

Allocation MemoryAllocator::allocate(const vk::MemoryRequirements& requirements, MemoryUsage usage,
                                     ResourceTiling tiling, const std::string& what) {
  if (requirements.size > maxAllocationSize_) {
    fail(what, " needs ", requirements.size,
         " bytes in one allocation, more than the device's maxMemoryAllocationSize of ", maxAllocationSize_, " bytes");
  }
  const uint32_t type = chooseMemoryType(requirements.memoryTypeBits, usage, what);
  const vk::DeviceSize alignment = std::max<vk::DeviceSize>(requirements.alignment, 16);
  if (requirements.size > blockSize_ / 2) {
    MemoryBlock& block = createBlock(type, tiling, requirements.size, true, what);
    return Allocation(&block, block.take(requirements.size, alignment), requirements.size);
  }
  for (auto& block : blocks_) {
    if (block->dedicated || block->memoryType != type || block->tiling != tiling) continue;
    const vk::DeviceSize offset = block->take(requirements.size, alignment);
    if (offset != block->size) return Allocation(block.get(), offset, requirements.size);
  }
  MemoryBlock& block = createBlock(type, tiling, blockSize_, false, what);
  return Allocation(&block, block.take(requirements.size, alignment), requirements.size);
}

void MemoryAllocator::releaseEmptyBlocks() {
  std::erase_if(blocks_, [](const std::unique_ptr<MemoryBlock>& block) { return block->used == 0; });
}

AllocatorStatistics MemoryAllocator::statistics() const {
  AllocatorStatistics stats;
  for (const auto& block : blocks_) {
    stats.blockBytes += block->size;
    stats.usedBytes += block->used;
    ++stats.blockCount;
  }
  return stats;
}

}  // namespace voltra::gpu
