#include "gpu/overlay_targets.hpp"

#include "gpu/context.hpp"
#include "gpu/swapchain.hpp"

namespace voltra::gpu {

OverlayTargets::OverlayTargets(Context& context, const Swapchain& swapchain) : context_(context) {
  const vk::AttachmentDescription attachment{.format = swapchain.format(),
                                             .samples = vk::SampleCountFlagBits::e1,
                                             .loadOp = vk::AttachmentLoadOp::eLoad,
                                             .storeOp = vk::AttachmentStoreOp::eStore,
                                             .stencilLoadOp = vk::AttachmentLoadOp::eDontCare,
                                             .stencilStoreOp = vk::AttachmentStoreOp::eDontCare,
                                             .initialLayout = vk::ImageLayout::eColorAttachmentOptimal,
                                             .finalLayout = vk::ImageLayout::ePresentSrcKHR};
  const vk::AttachmentReference reference{.attachment = 0, .layout = vk::ImageLayout::eColorAttachmentOptimal};
  const vk::SubpassDescription subpass{.pipelineBindPoint = vk::PipelineBindPoint::eGraphics,
                                       .colorAttachmentCount = 1,
                                       .pColorAttachments = &reference};
  // The image's contents come from a copy (the frame's blit): the UI draws after it.
  const vk::SubpassDependency dependency{
      .srcSubpass = VK_SUBPASS_EXTERNAL,
      .dstSubpass = 0,
      .srcStageMask = vk::PipelineStageFlagBits::eTransfer | vk::PipelineStageFlagBits::eColorAttachmentOutput,
      .dstStageMask = vk::PipelineStageFlagBits::eColorAttachmentOutput,
      .srcAccessMask = vk::AccessFlagBits::eTransferWrite | vk::AccessFlagBits::eColorAttachmentWrite,
      .dstAccessMask = vk::AccessFlagBits::eColorAttachmentRead | vk::AccessFlagBits::eColorAttachmentWrite};
  renderPass_ = vk::raii::RenderPass(context.device(), vk::RenderPassCreateInfo{.attachmentCount = 1,
                                                                                .pAttachments = &attachment,
                                                                                .subpassCount = 1,
                                                                                .pSubpasses = &subpass,
                                                                                .dependencyCount = 1,
                                                                                .pDependencies = &dependency});
  context.setName(*renderPass_, "overlay render pass");
  // The UI library allocates a set per texture: its font atlas, and few others.
  const vk::DescriptorPoolSize sizes[] = {{.type = vk::DescriptorType::eCombinedImageSampler, .descriptorCount = 16}};
  descriptorPool_ = vk::raii::DescriptorPool(
      context.device(), vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                     .maxSets = 16,
                                                     .poolSizeCount = 1,
                                                     .pPoolSizes = sizes});
  rebuildFramebuffers(swapchain);
}

void OverlayTargets::rebuildFramebuffers(const Swapchain& swapchain) {
  framebuffers_.clear();
  for (uint32_t i = 0; i < swapchain.imageCount(); ++i) {
    const vk::ImageView view = swapchain.view(i);
    framebuffers_.emplace_back(context_.device(), vk::FramebufferCreateInfo{.renderPass = *renderPass_,
                                                                            .attachmentCount = 1,
                                                                            .pAttachments = &view,
                                                                            .width = swapchain.extent().width,
                                                                            .height = swapchain.extent().height,
                                                                            .layers = 1});
  }
}

}  // namespace voltra::gpu
