// Frames in flight for a window: each slot has its command buffer, the fence its last
// submit signals and the semaphore its swapchain image's acquisition signals, so the CPU
// records frame n+1 while the device still draws frame n.
#pragma once

#include <vector>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

struct FrameSlot {
  vk::raii::CommandPool pool{nullptr};
  vk::raii::CommandBuffer commands{nullptr};
  vk::raii::Fence submitted{nullptr};  // created signalled: the first wait returns at once
  vk::raii::Semaphore acquired{nullptr};
};

class FramesInFlight {
 public:
  FramesInFlight(Context& context, int count);

  // The next slot, once its previous submit has finished (its fence is then reset by the
  // caller just before it submits again, so that an early exit leaves it signalled).
  FrameSlot& next();
  // Waits for every slot's last submit.
  void waitAll();
  int count() const { return static_cast<int>(slots_.size()); }

 private:
  Context& context_;
  std::vector<FrameSlot> slots_;
  int current_ = -1;
};

}  // namespace voltra::gpu
