#include "view/presenter.hpp"

#include <algorithm>
#include <cstring>

#include <imgui.h>
#include <imgui_impl_vulkan.h>

#include "core/error.hpp"
#include "gpu/commands.hpp"

namespace voltra::view {
namespace {

constexpr vk::Format kPixelFormat = vk::Format::eR8G8B8A8Unorm;

void checkUiResult(VkResult result) {
  if (result < 0) fail("Dear ImGui's Vulkan backend: ", vk::to_string(static_cast<vk::Result>(result)));
}

vk::Extent2D extentOf(glm::ivec2 size) { return {static_cast<uint32_t>(size.x), static_cast<uint32_t>(size.y)}; }

// The largest rectangle of the image's aspect that fits the window, centred.
std::pair<vk::Offset3D, vk::Offset3D> fitted(int width, int height, vk::Extent2D window) {
  const double scale = std::min(double(window.width) / width, double(window.height) / height);
  const int w = std::max(1, int(width * scale + 0.5)), h = std::max(1, int(height * scale + 0.5));
  const int x = (int(window.width) - w) / 2, y = (int(window.height) - h) / 2;
  return {vk::Offset3D{x, y, 0}, vk::Offset3D{x + w, y + h, 1}};
}

}  // namespace

Presenter::Presenter(gpu::Context& context, Window& window)
    : context_(context),
      window_(window),
      swapchain_(context, extentOf(window.framebufferSize())),
      overlay_(context, swapchain_),
      frames_(context, kFramesInFlight),
      slotTargets_(kFramesInFlight) {
  const auto features = context.physicalDevice().getFormatProperties(kPixelFormat).optimalTilingFeatures;
  if (!(features & vk::FormatFeatureFlagBits::eBlitSrc) ||
      !(features & vk::FormatFeatureFlagBits::eSampledImageFilterLinear)) {
    fail("device '", context.deviceName(), "' cannot blit R8G8B8A8 images with linear filtering");
  }
  if (!(context.physicalDevice().getFormatProperties(swapchain_.format()).optimalTilingFeatures &
        vk::FormatFeatureFlagBits::eBlitDst)) {
    fail("device '", context.deviceName(), "' cannot blit into the window's ", vk::to_string(swapchain_.format()),
         " images");
  }
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = *context.instance();
  info.PhysicalDevice = *context.physicalDevice();
  info.Device = *context.device();
  info.QueueFamily = context.queueFamily();
  info.Queue = *context.queue();
  info.DescriptorPool = overlay_.descriptorPool();
  info.Subpass = 0;
  info.MinImageCount = std::max(2u, swapchain_.minImageCount());
  info.ImageCount = std::max(info.MinImageCount, swapchain_.imageCount());
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = &checkUiResult;
  if (!ImGui_ImplVulkan_Init(&info, overlay_.renderPass())) fail("Dear ImGui's Vulkan backend did not initialise");
  uiBackend_ = true;
  gpu::CommandSubmitter submitter(context);
  submitter.submitAndWait([](const vk::raii::CommandBuffer& cmd) {
    if (!ImGui_ImplVulkan_CreateFontsTexture(*cmd)) fail("Dear ImGui could not upload its font");
  });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Presenter::~Presenter() {
  context_.device().waitIdle();
  if (uiBackend_) ImGui_ImplVulkan_Shutdown();
}

void Presenter::recreateSwapchain() {
  context_.device().waitIdle();
  swapchain_.recreate(extentOf(window_.framebufferSize()));
  overlay_.rebuildFramebuffers(swapchain_);
  ImGui_ImplVulkan_SetMinImageCount(std::max(2u, swapchain_.minImageCount()));
}

void Presenter::ensureSlotTargets(SlotTargets& targets, int width, int height) {
  if (targets.image && targets.width == width && targets.height == height) return;
  // The slot's fence has been waited for: nothing uses the old ones.
  targets.image.reset();
  targets.staging.reset();
  targets.staging =
      std::make_unique<gpu::Buffer>(context_, vk::DeviceSize(width) * height * 4, vk::BufferUsageFlagBits::eTransferSrc,
                                    gpu::MemoryUsage::kUpload, "viewer pixels");
  targets.image = std::make_unique<gpu::Image>(
      context_, gpu::ImageDesc{.format = kPixelFormat,
                               .extent = {uint32_t(width), uint32_t(height), 1},
                               // Sampled only because gpu::Image gives every image a view.
                               .usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc |
                                        vk::ImageUsageFlagBits::eSampled,
                               .name = "viewer image"});
  targets.width = width;
  targets.height = height;
}

bool Presenter::present(const DisplayPixels& pixels, ImDrawData* ui) {
  const glm::ivec2 size = window_.framebufferSize();
  if (size.x == 0 || size.y == 0) return false;  // minimised
  if (swapchain_.extent().width != uint32_t(size.x) || swapchain_.extent().height != uint32_t(size.y)) {
    recreateSwapchain();
  }
  gpu::FrameSlot& slot = frames_.next();
  slot_ = (slot_ + 1) % kFramesInFlight;
  SlotTargets& targets = slotTargets_[slot_];
  const std::optional<uint32_t> index = swapchain_.acquire(*slot.acquired);
  if (!index) {
    recreateSwapchain();
    return false;
  }
  const bool hasPixels = pixels.width > 0 && pixels.height > 0;
  if (hasPixels) {
    ensureSlotTargets(targets, pixels.width, pixels.height);
    std::memcpy(targets.staging->mapped().data(), pixels.rgba.data(), pixels.rgba.size());
  } else {
    ensureSlotTargets(targets, 1, 1);
  }
  context_.device().resetFences({*slot.submitted});

  const vk::raii::CommandBuffer& cmd = slot.commands;
  cmd.reset();
  cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  const vk::Image target = swapchain_.image(*index);
  const gpu::Access acquiredAccess{vk::PipelineStageFlagBits2::eAllTransfer, vk::AccessFlagBits2::eNone};
  const gpu::Access transferWrite{vk::PipelineStageFlagBits2::eAllTransfer, vk::AccessFlagBits2::eTransferWrite};
  const gpu::Access transferRead{vk::PipelineStageFlagBits2::eAllTransfer, vk::AccessFlagBits2::eTransferRead};
  const gpu::Access attachment{vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                               vk::AccessFlagBits2::eColorAttachmentRead | vk::AccessFlagBits2::eColorAttachmentWrite};
  if (hasPixels) {
    gpu::imageBarrier(cmd, targets.image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                      gpu::access::kNone, transferWrite);
    const vk::BufferImageCopy copy{.bufferOffset = 0,
                                   .imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor,
                                                        .mipLevel = 0,
                                                        .baseArrayLayer = 0,
                                                        .layerCount = 1},
                                   .imageExtent = {uint32_t(pixels.width), uint32_t(pixels.height), 1}};
    cmd.copyBufferToImage(targets.staging->handle(), targets.image->handle(), vk::ImageLayout::eTransferDstOptimal,
                          copy);
    gpu::imageBarrier(cmd, targets.image->handle(), vk::ImageLayout::eTransferDstOptimal,
                      vk::ImageLayout::eTransferSrcOptimal, transferWrite, transferRead);
  }
  gpu::imageBarrier(cmd, target, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal, acquiredAccess,
                    transferWrite);
  const vk::ClearColorValue background{std::array<float, 4>{0.0f, 0.0f, 0.0f, 1.0f}};
  cmd.clearColorImage(target, vk::ImageLayout::eTransferDstOptimal, background, gpu::Image::wholeColorRange());
  if (hasPixels) {
    gpu::imageBarrier(cmd, target, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eTransferDstOptimal,
                      transferWrite, transferWrite);
    const auto [lo, hi] = fitted(pixels.width, pixels.height, swapchain_.extent());
    const vk::ImageSubresourceLayers layers{
        .aspectMask = vk::ImageAspectFlagBits::eColor, .mipLevel = 0, .baseArrayLayer = 0, .layerCount = 1};
    const vk::ImageBlit blit{
        .srcSubresource = layers,
        .srcOffsets = std::array<vk::Offset3D, 2>{vk::Offset3D{0, 0, 0}, vk::Offset3D{pixels.width, pixels.height, 1}},
        .dstSubresource = layers,
        .dstOffsets = std::array<vk::Offset3D, 2>{lo, hi}};
    cmd.blitImage(targets.image->handle(), vk::ImageLayout::eTransferSrcOptimal, target,
                  vk::ImageLayout::eTransferDstOptimal, blit, vk::Filter::eLinear);
  }
  gpu::imageBarrier(cmd, target, vk::ImageLayout::eTransferDstOptimal, vk::ImageLayout::eColorAttachmentOptimal,
                    transferWrite, attachment);
  const vk::RenderPassBeginInfo pass{.renderPass = overlay_.renderPass(),
                                     .framebuffer = overlay_.framebuffer(*index),
                                     .renderArea = {.offset = {0, 0}, .extent = swapchain_.extent()}};
  cmd.beginRenderPass(pass, vk::SubpassContents::eInline);
  if (ui) ImGui_ImplVulkan_RenderDrawData(ui, *cmd);
  cmd.endRenderPass();
  cmd.end();

  const vk::SemaphoreSubmitInfo wait{.semaphore = *slot.acquired, .stageMask = acquiredAccess.stage};
  const vk::SemaphoreSubmitInfo signal{.semaphore = swapchain_.drawnSemaphore(*index),
                                       .stageMask = vk::PipelineStageFlagBits2::eColorAttachmentOutput};
  const vk::CommandBufferSubmitInfo commands{.commandBuffer = *cmd};
  context_.queue().submit2(vk::SubmitInfo2{.waitSemaphoreInfoCount = 1,
                                           .pWaitSemaphoreInfos = &wait,
                                           .commandBufferInfoCount = 1,
                                           .pCommandBufferInfos = &commands,
                                           .signalSemaphoreInfoCount = 1,
                                           .pSignalSemaphoreInfos = &signal},
                           *slot.submitted);
  if (!swapchain_.present(*index)) recreateSwapchain();
  return true;
}

}  // namespace voltra::view
