#include "gpu/rendering.hpp"

#include <vector>

namespace voltra::gpu {

RenderingScope::RenderingScope(const vk::raii::CommandBuffer& cmd, vk::Extent2D extent,
                               std::span<const RenderTarget> targets)
    : cmd_(cmd) {
  std::vector<vk::RenderingAttachmentInfo> attachments;
  for (const RenderTarget& target : targets) {
    attachments.push_back({.imageView = target.view,
                           .imageLayout = target.layout,
                           .loadOp = target.clear ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad,
                           .storeOp = vk::AttachmentStoreOp::eStore,
                           .clearValue = vk::ClearValue(vk::ClearColorValue(target.clearValue))});
  }
  cmd.beginRendering(vk::RenderingInfo{.renderArea = {.offset = {0, 0}, .extent = extent},
                                       .layerCount = 1,
                                       .colorAttachmentCount = static_cast<uint32_t>(attachments.size()),
                                       .pColorAttachments = attachments.data()});
}

RenderingScope::~RenderingScope() { cmd_.endRendering(); }

}  // namespace voltra::gpu
