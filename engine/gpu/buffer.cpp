#include "gpu/buffer.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

Buffer::Buffer(Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage, MemoryUsage memoryUsage,
               const std::string& name)
    : name_(name), size_(size) {
  if (size == 0) fail("buffer '", name, "' has size 0");
  buffer_ = vk::raii::Buffer(
      context.device(), vk::BufferCreateInfo{.size = size, .usage = usage, .sharingMode = vk::SharingMode::eExclusive});
  allocation_ = context.allocator().allocate(buffer_.getMemoryRequirements(), memoryUsage, ResourceTiling::kLinear,
                                             "buffer '" + name + "'");
  buffer_.bindMemory(allocation_.memory(), allocation_.offset());
  context.setName(*buffer_, name);
}

std::span<std::byte> Buffer::mapped() {
  std::byte* data = allocation_.mapped();
  if (!data) fail("buffer '", name_, "' is not host-visible");
  return {data, static_cast<std::size_t>(size_)};
}

}  // namespace voltra::gpu
