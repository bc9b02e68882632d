#include "gpu/image.hpp"

#include "core/error.hpp"
#include "gpu/context.hpp"

namespace voltra::gpu {

uint32_t texelSize(vk::Format format) {
  switch (format) {
    case vk::Format::eR8Unorm:
    case vk::Format::eR8Uint: return 1;
    case vk::Format::eR16Unorm:
    case vk::Format::eR16Sfloat:
    case vk::Format::eR16Uint: return 2;
    case vk::Format::eR32Sfloat:
    case vk::Format::eR32Uint:
    case vk::Format::eR8G8B8A8Unorm:
    case vk::Format::eR8G8B8A8Snorm: return 4;
    case vk::Format::eR16G16B16A16Unorm:
    case vk::Format::eR16G16B16A16Snorm:
    case vk::Format::eR16G16B16A16Sfloat:
    case vk::Format::eR16G16B16A16Uint:
    case vk::Format::eR32G32Sfloat: return 8;
    case vk::Format::eR32G32B32A32Sfloat:
    case vk::Format::eR32G32B32A32Uint: return 16;
    default: fail("texelSize: format ", vk::to_string(format), " is not used by voltra");
  }
}

Image::Image(Context& context, const ImageDesc& desc) : desc_(desc) {
  const auto& limits = context.limits();
  if (desc.type == vk::ImageType::e3D) {
    const uint32_t largest = std::max({desc.extent.width, desc.extent.height, desc.extent.depth});
    if (largest > limits.maxImageDimension3D) {
      fail("3D image '", desc.name, "' of ", desc.extent.width, "x", desc.extent.height, "x", desc.extent.depth, " ",
           vk::to_string(desc.format), " exceeds maxImageDimension3D=", limits.maxImageDimension3D);
    }
  }
  image_ = vk::raii::Image(context.device(), vk::ImageCreateInfo{.imageType = desc.type,
                                                                 .format = desc.format,
                                                                 .extent = desc.extent,
                                                                 .mipLevels = 1,
                                                                 .arrayLayers = 1,
                                                                 .samples = vk::SampleCountFlagBits::e1,
                                                                 .tiling = vk::ImageTiling::eOptimal,
                                                                 .usage = desc.usage,
                                                                 .sharingMode = vk::SharingMode::eExclusive,
                                                                 .initialLayout = vk::ImageLayout::eUndefined});
  allocation_ = context.allocator().allocate(image_.getMemoryRequirements(), MemoryUsage::kDeviceLocal,
                                             ResourceTiling::kOptimal, "image '" + desc.name + "'");
  image_.bindMemory(allocation_.memory(), allocation_.offset());
  const vk::ImageViewType viewType = desc.type == vk::ImageType::e3D   ? vk::ImageViewType::e3D
                                     : desc.type == vk::ImageType::e2D ? vk::ImageViewType::e2D
                                                                       : vk::ImageViewType::e1D;
  view_ = vk::raii::ImageView(
      context.device(),
      vk::ImageViewCreateInfo{
          .image = *image_, .viewType = viewType, .format = desc.format, .subresourceRange = wholeColorRange()});
  context.setName(*image_, desc.name);
  context.setName(*view_, desc.name + " view");
}

}  // namespace voltra::gpu
