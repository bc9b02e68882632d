// A scope of dynamic rendering: begins rendering into colour attachments (each loaded or
// cleared, and stored) on construction and ends it on destruction, so a draw can only be
// recorded between the two.
#pragma once

#include <array>
#include <span>

#include "gpu/vk.hpp"

namespace voltra::gpu {

struct RenderTarget {
  vk::ImageView view;
  vk::ImageLayout layout = vk::ImageLayout::eGeneral;
  bool clear = false;  // else the attachment's contents are loaded
  std::array<float, 4> clearValue{0.0f, 0.0f, 0.0f, 0.0f};
};

class RenderingScope {
 public:
  RenderingScope(const vk::raii::CommandBuffer& cmd, vk::Extent2D extent, std::span<const RenderTarget> targets);
  ~RenderingScope();
  RenderingScope(const RenderingScope&) = delete;
  RenderingScope& operator=(const RenderingScope&) = delete;

 private:
  const vk::raii::CommandBuffer& cmd_;
};

}  // namespace voltra::gpu
