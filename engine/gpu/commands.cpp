#include "gpu/commands.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"

namespace voltra::gpu {

CommandSubmitter::CommandSubmitter(Context& context) : context_(context) {
  pool_ = vk::raii::CommandPool(context.device(),
                                vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eTransient,
                                                          .queueFamilyIndex = context.queueFamily()});
  fence_ = vk::raii::Fence(context.device(), vk::FenceCreateInfo{});
}

void CommandSubmitter::submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record,
                                     std::chrono::seconds timeout) {
  vk::raii::CommandBuffers buffers(
      context_.device(),
      vk::CommandBufferAllocateInfo{
          .commandPool = *pool_, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
  const vk::raii::CommandBuffer& cmd = buffers.front();
  cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  record(cmd);
  cmd.end();

  const vk::CommandBufferSubmitInfo cmdInfo{.commandBuffer = *cmd};
  context_.queue().submit2(vk::SubmitInfo2{.commandBufferInfoCount = 1, .pCommandBufferInfos = &cmdInfo}, *fence_);
  const auto nanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  const vk::Result result = context_.device().waitForFences({*fence_}, VK_TRUE, static_cast<uint64_t>(nanoseconds));
  if (result == vk::Result::eTimeout) {
    fail("the GPU did not finish within ", timeout.count(), " s (device '", context_.deviceName(), "')");
  }
  context_.device().resetFences({*fence_});
}

void imageBarrier(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageLayout oldLayout,
                  vk::ImageLayout newLayout, Access before, Access after) {
  const vk::ImageMemoryBarrier2 barrier{.srcStageMask = before.stage,
                                        .srcAccessMask = before.access,
                                        .dstStageMask = after.stage,
                                        .dstAccessMask = after.access,
                                        .oldLayout = oldLayout,
                                        .newLayout = newLayout,
                                        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .image = image,
                                        .subresourceRange = Image::wholeColorRange()};
  cmd.pipelineBarrier2(vk::DependencyInfo{.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

void bufferBarrier(const vk::raii::CommandBuffer& cmd, vk::Buffer buffer, Access before, Access after) {
  const vk::BufferMemoryBarrier2 barrier{.srcStageMask = before.stage,
                                         .srcAccessMask = before.access,
                                         .dstStageMask = after.stage,
                                         .dstAccessMask = after.access,
                                         .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                         .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                         .buffer = buffer,
                                         .offset = 0,
                                         .size = VK_WHOLE_SIZE};
  cmd.pipelineBarrier2(vk::DependencyInfo{.bufferMemoryBarrierCount = 1, .pBufferMemoryBarriers = &barrier});
}

}  // namespace voltra::gpu
