#include "render/geometry_layer.hpp"

#include "core/error.hpp"

namespace voltra::render {
namespace {

gpu::ImageDesc layerDesc(const gpu::Context& context, glm::ivec2 size, vk::Format format, const char* name) {
  // Blending into these formats and storage reads are not among Vulkan's required features.
  if (!context.supportsFormatFeatures(
          format, vk::FormatFeatureFlagBits::eColorAttachmentBlend | vk::FormatFeatureFlagBits::eStorageImage)) {
    fail("the device ", context.deviceName(), " cannot blend into or read back ", vk::to_string(format),
         " images, needed for the ", name, " (splats and lines)");
  }
  return {.type = vk::ImageType::e2D,
          .format = format,
          .extent = {uint32_t(size.x), uint32_t(size.y), 1},
          // Transfers: a transition's arrived splats are copied in (render/arrived_splats.hpp).
          .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eColorAttachment |
                   vk::ImageUsageFlagBits::eTransferSrc | vk::ImageUsageFlagBits::eTransferDst,
          .name = name};
}

}  // namespace

GeometryLayer::GeometryLayer(gpu::Context& context, glm::ivec2 size, bool oit)
    : size_(size),
      color_(context,
             layerDesc(context, size, kColorFormat, oit ? "geometry layer accumulation" : "geometry layer colour")),
      moments_(context, layerDesc(context, size, kMomentsFormat, "geometry layer depth moments")),
      revealage_(oit ? std::make_unique<gpu::Image>(
                           context, layerDesc(context, size, kRevealageFormat, "geometry layer revealage"))
                     : nullptr) {}

std::vector<const gpu::Image*> GeometryLayer::images() const {
  std::vector<const gpu::Image*> images = {&color_, &moments_};
  if (revealage_) images.push_back(revealage_.get());
  return images;
}

}  // namespace voltra::render
