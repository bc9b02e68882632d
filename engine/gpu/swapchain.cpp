#include "gpu/swapchain.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {
namespace {

// The viewer copies 8-bit values that PNG files hold unchanged (image_writer.hpp), so a
// UNORM swapchain shows what a PNG viewer shows; an sRGB one would encode them twice.
vk::SurfaceFormatKHR chooseFormat(const std::vector<vk::SurfaceFormatKHR>& formats) {
  for (vk::Format wanted : {vk::Format::eB8G8R8A8Unorm, vk::Format::eR8G8B8A8Unorm}) {
    for (const auto& format : formats) {
      if (format.format == wanted && format.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear) return format;
    }
  }
  fail("the window's surface offers no B8G8R8A8 or R8G8B8A8 UNORM format (", formats.size(), " formats)");
}

}  // namespace

Swapchain::Swapchain(Context& context, vk::Extent2D size) : context_(context) {
  const auto formats = context_.physicalDevice().getSurfaceFormatsKHR(context_.surface());
  const vk::SurfaceFormatKHR chosen = chooseFormat(formats);
  format_ = chosen.format;
  colorSpace_ = chosen.colorSpace;
  create(size);
}

void Swapchain::recreate(vk::Extent2D size) {
  views_.clear();
  create(size);
}

void Swapchain::create(vk::Extent2D size) {
  const vk::SurfaceKHR surface = context_.surface();
  const auto caps = context_.physicalDevice().getSurfaceCapabilitiesKHR(surface);
  const vk::ImageUsageFlags usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferDst;
  if ((caps.supportedUsageFlags & usage) != usage)
    fail("the window's swapchain images cannot be both copied to and drawn into (supported usage ",
         vk::to_string(caps.supportedUsageFlags), ")");
  // 0xFFFFFFFF: the surface takes the swapchain's size, which is then ours to choose.
  if (caps.currentExtent.width != std::numeric_limits<uint32_t>::max()) {
    extent_ = caps.currentExtent;
  } else {
    extent_ = vk::Extent2D{std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                           std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  }
  minImageCount_ = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) minImageCount_ = std::min(minImageCount_, caps.maxImageCount);
  // FIFO is the one mode every surface has; it also paces the loop to the display.
  const vk::SwapchainCreateInfoKHR info{.surface = surface,
                                        .minImageCount = minImageCount_,
                                        .imageFormat = format_,
                                        .imageColorSpace = colorSpace_,
                                        .imageExtent = extent_,
                                        .imageArrayLayers = 1,
                                        .imageUsage = usage,
                                        .imageSharingMode = vk::SharingMode::eExclusive,
                                        .preTransform = caps.currentTransform,
                                        .compositeAlpha = vk::CompositeAlphaFlagBitsKHR::eOpaque,
                                        .presentMode = vk::PresentModeKHR::eFifo,
                                        .clipped = VK_TRUE,
                                        .oldSwapchain = *swapchain_};
  if (!(caps.supportedCompositeAlpha & vk::CompositeAlphaFlagBitsKHR::eOpaque))
    fail("the window's surface has no opaque composite alpha");
  vk::raii::SwapchainKHR next(context_.device(), info);
  swapchain_ = std::move(next);
  images_ = swapchain_.getImages();
  for (std::size_t i = 0; i < images_.size(); ++i) {
    views_.emplace_back(context_.device(),
                        vk::ImageViewCreateInfo{.image = images_[i],
                                                .viewType = vk::ImageViewType::e2D,
                                                .format = format_,
                                                .subresourceRange = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                                     .baseMipLevel = 0,
                                                                     .levelCount = 1,
                                                                     .baseArrayLayer = 0,
                                                                     .layerCount = 1}});
  }
  // The semaphores outlive a recreation: a present may still hold one the queue has waited on.
  while (drawn_.size() < images_.size()) drawn_.emplace_back(context_.device(), vk::SemaphoreCreateInfo{});
}

std::optional<uint32_t> Swapchain::acquire(vk::Semaphore acquired) {
  uint32_t index = 0;
  // The C entry point: Vulkan-Hpp throws for VK_ERROR_OUT_OF_DATE_KHR, which is expected here.
  const vk::Result result = static_cast<vk::Result>(context_.device().getDispatcher()->vkAcquireNextImageKHR(
      *context_.device(), *swapchain_, std::numeric_limits<uint64_t>::max(), acquired, VK_NULL_HANDLE, &index));
  if (result == vk::Result::eErrorOutOfDateKHR) return std::nullopt;
  if (result != vk::Result::eSuccess && result != vk::Result::eSuboptimalKHR)
    fail("vkAcquireNextImageKHR failed: ", vk::to_string(result));
  return index;
}

bool Swapchain::present(uint32_t index) {
  const vk::SwapchainKHR handle = *swapchain_;
  const vk::Semaphore wait = *drawn_[index];
  const VkPresentInfoKHR info{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                              .waitSemaphoreCount = 1,
                              .pWaitSemaphores = reinterpret_cast<const VkSemaphore*>(&wait),
                              .swapchainCount = 1,
                              .pSwapchains = reinterpret_cast<const VkSwapchainKHR*>(&handle),
                              .pImageIndices = &index};
  const vk::Result result =
      static_cast<vk::Result>(context_.device().getDispatcher()->vkQueuePresentKHR(*context_.queue(), &info));
  if (result == vk::Result::eErrorOutOfDateKHR || result == vk::Result::eSuboptimalKHR) return false;
  if (result != vk::Result::eSuccess) fail("vkQueuePresentKHR failed: ", vk::to_string(result));
  return true;
}

}  // namespace voltra::gpu
