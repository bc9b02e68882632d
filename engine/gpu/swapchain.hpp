// The window's swapchain: its images and views, and a semaphore per image that says its
// frame is drawn (signalled by the frame's submit, waited by the present). Recreated on a
// new size or when the surface says it is out of date; the caller waits for the device
// first, so no old image is still in use.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class Swapchain {
 public:
  // `size`: the window's framebuffer in pixels, used where the surface leaves it to us.
  Swapchain(Context& context, vk::Extent2D size);

  void recreate(vk::Extent2D size);

  // The next image to draw into, signalling `acquired` when it may be written; nullopt
  // when the swapchain no longer matches the surface (recreate, then try again).
  std::optional<uint32_t> acquire(vk::Semaphore acquired);
  // Presents image `index` once drawnSemaphore(index) is signalled. False where the
  // swapchain should be recreated (out of date or suboptimal).
  bool present(uint32_t index);

  vk::Format format() const { return format_; }
  vk::Extent2D extent() const { return extent_; }
  uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
  uint32_t minImageCount() const { return minImageCount_; }
  vk::Image image(uint32_t index) const { return images_[index]; }
  vk::ImageView view(uint32_t index) const { return *views_[index]; }
  vk::Semaphore drawnSemaphore(uint32_t index) const { return *drawn_[index]; }

 private:
  void create(vk::Extent2D size);

  Context& context_;
  vk::Format format_ = vk::Format::eUndefined;
  vk::ColorSpaceKHR colorSpace_ = vk::ColorSpaceKHR::eSrgbNonlinear;
  vk::Extent2D extent_{};
  uint32_t minImageCount_ = 0;
  vk::raii::SwapchainKHR swapchain_{nullptr};
  std::vector<vk::Image> images_;  // owned by the swapchain
  std::vector<vk::raii::ImageView> views_;
  std::vector<vk::raii::Semaphore> drawn_;
};

}  // namespace voltra::gpu
