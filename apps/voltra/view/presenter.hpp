// Puts frames on the window: the frame's 8-bit pixels go into a staging buffer, are copied
// to an image of the frame's size and blitted (scaled, linear) onto the swapchain image,
// and the UI is drawn over it by Dear ImGui's Vulkan backend, whose lifetime this class
// holds. Two frames in flight, each with its own staging buffer and image. A window
// of a new size (or a surface out of date) recreates the swapchain; a minimised window
// presents nothing.
#pragma once

#include <memory>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/frames_in_flight.hpp"
#include "gpu/image.hpp"
#include "gpu/overlay_targets.hpp"
#include "gpu/swapchain.hpp"
#include "view/display_pixels.hpp"
#include "view/window.hpp"

struct ImDrawData;

namespace voltra::view {

class Presenter {
 public:
  static constexpr int kFramesInFlight = 2;

  Presenter(gpu::Context& context, Window& window);
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  // Shows `pixels` (empty: the background) scaled to fit the window, and `ui` over it.
  // False where nothing was presented (minimised; a swapchain recreated first).
  bool present(const DisplayPixels& pixels, ImDrawData* ui);

 private:
  struct SlotTargets {
    std::unique_ptr<gpu::Buffer> staging;
    std::unique_ptr<gpu::Image> image;
    int width = 0, height = 0;  // the image's size
  };
  void recreateSwapchain();
  void ensureSlotTargets(SlotTargets& targets, int width, int height);

  gpu::Context& context_;
  Window& window_;
  gpu::Swapchain swapchain_;
  gpu::OverlayTargets overlay_;
  gpu::FramesInFlight frames_;
  std::vector<SlotTargets> slotTargets_;
  int slot_ = -1;
  bool uiBackend_ = false;
};

}  // namespace voltra::view
