// What a UI library that draws with a render pass needs to draw over a swapchain image
// (Dear ImGui 1.86's Vulkan backend has no dynamic rendering): a render pass that keeps
// the image's contents and leaves it ready to present, a framebuffer per swapchain image,
// and a descriptor pool for the library's own sets.
#pragma once

#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;
class Swapchain;

class OverlayTargets {
 public:
  // The render pass expects the image in COLOR_ATTACHMENT_OPTIMAL, written by a copy
  // before it (its external dependency), and leaves it in PRESENT_SRC_KHR.
  OverlayTargets(Context& context, const Swapchain& swapchain);

  // After the swapchain was recreated.
  void rebuildFramebuffers(const Swapchain& swapchain);

  vk::RenderPass renderPass() const { return *renderPass_; }
  vk::Framebuffer framebuffer(uint32_t image) const { return *framebuffers_[image]; }
  vk::DescriptorPool descriptorPool() const { return *descriptorPool_; }

 private:
  Context& context_;
  vk::raii::RenderPass renderPass_{nullptr};
  vk::raii::DescriptorPool descriptorPool_{nullptr};
  std::vector<vk::raii::Framebuffer> framebuffers_;
};

}  // namespace voltra::gpu
