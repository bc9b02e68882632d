#include "gpu/frames_in_flight.hpp"

#include <cstdint>

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {
namespace {

// A frame that does not finish in this long means a lost or stuck device, not a slow one.
constexpr uint64_t kFrameTimeoutNs = 600ull * 1000 * 1000 * 1000;

void waitFence(const Context& context, const vk::raii::Fence& fence) {
  const vk::Result result = context.device().waitForFences({*fence}, VK_TRUE, kFrameTimeoutNs);
  if (result == vk::Result::eTimeout) fail("a frame did not finish within 600 s (device '", context.deviceName(), "')");
}

}  // namespace

FramesInFlight::FramesInFlight(Context& context, int count) : context_(context) {
  if (count < 1) fail("frames in flight: ", count, " (at least 1)");
  for (int i = 0; i < count; ++i) {
    FrameSlot slot;
    slot.pool = vk::raii::CommandPool(
        context.device(), vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                                    .queueFamilyIndex = context.queueFamily()});
    vk::raii::CommandBuffers buffers(
        context.device(),
        vk::CommandBufferAllocateInfo{
            .commandPool = *slot.pool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    slot.commands = std::move(buffers.front());
    slot.submitted =
        vk::raii::Fence(context.device(), vk::FenceCreateInfo{.flags = vk::FenceCreateFlagBits::eSignaled});
    slot.acquired = vk::raii::Semaphore(context.device(), vk::SemaphoreCreateInfo{});
    context.setName(*slot.commands, concat("frame slot ", i));
    slots_.push_back(std::move(slot));
  }
}

FrameSlot& FramesInFlight::next() {
  current_ = (current_ + 1) % count();
  FrameSlot& slot = slots_[current_];
  waitFence(context_, slot.submitted);
  return slot;
}

void FramesInFlight::waitAll() {
  for (const FrameSlot& slot : slots_) waitFence(context_, slot.submitted);
}

}  // namespace voltra::gpu
