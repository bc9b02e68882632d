// An image, its memory and one view of the whole image, owned together.
// Layout is not tracked here: passes state the layouts they need in their barriers.
#pragma once

#include <string>

#include "gpu/allocator.hpp"
#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

struct ImageDesc {
  vk::ImageType type = vk::ImageType::e2D;
  vk::Format format = vk::Format::eR8Unorm;
  vk::Extent3D extent{1, 1, 1};
  vk::ImageUsageFlags usage;
  std::string name;
};

class Image {
 public:
  Image(Context& context, const ImageDesc& desc);

  vk::Image handle() const { return *image_; }
  vk::ImageView view() const { return *view_; }
  vk::Format format() const { return desc_.format; }
  vk::Extent3D extent() const { return desc_.extent; }
  const std::string& name() const { return desc_.name; }
  vk::DeviceSize memorySize() const { return allocation_.size(); }

  static vk::ImageSubresourceRange wholeColorRange() {
    return {.aspectMask = vk::ImageAspectFlagBits::eColor,
            .baseMipLevel = 0,
            .levelCount = 1,
            .baseArrayLayer = 0,
            .layerCount = 1};
  }

 private:
  ImageDesc desc_;
  Allocation allocation_;
  vk::raii::Image image_{nullptr};
  vk::raii::ImageView view_{nullptr};
};

// Bytes per texel of the formats voltra uses (the staging code needs them).
uint32_t texelSize(vk::Format format);

}  // namespace voltra::gpu
