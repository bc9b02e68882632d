#include "render/frame_targets.hpp"

#include "core/error.hpp"

namespace voltra::render {
namespace {

constexpr std::array<vk::Format, 3> kPlaceholderFormats = {vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32Sfloat,
                                                           vk::Format::eR32Sfloat};

gpu::ImageDesc targetDesc(glm::ivec2 size, const char* name, vk::Format format = FrameTargets::kFormat) {
  return {.type = vk::ImageType::e2D,
          .format = format,
          .extent = {uint32_t(size.x), uint32_t(size.y), 1},
          .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc |
                   vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eColorAttachment,
          .name = name};
}

}  // namespace

FrameTargets::FrameTargets(gpu::Context& context, glm::ivec2 size)
    : size_(size),
      color_(context, targetDesc(size, "colour target")),
      rayInfo_(context, targetDesc(size, "ray info target")),
      placeholders_{gpu::Image(context, targetDesc({1, 1}, "placeholder RGBA32F", kPlaceholderFormats[0])),
                    gpu::Image(context, targetDesc({1, 1}, "placeholder RG32F", kPlaceholderFormats[1])),
                    gpu::Image(context, targetDesc({1, 1}, "placeholder R32F", kPlaceholderFormats[2]))} {}

const gpu::Image& FrameTargets::placeholder(vk::Format format) const {
  for (std::size_t i = 0; i < kPlaceholderFormats.size(); ++i)
    if (kPlaceholderFormats[i] == format) return placeholders_[i];
  fail("no placeholder image of format ", vk::to_string(format));
}

std::vector<const gpu::Image*> FrameTargets::placeholders() const {
  return {&placeholders_[0], &placeholders_[1], &placeholders_[2]};
}

vk::DeviceSize FrameTargets::bytes() const { return vk::DeviceSize(size_.x) * size_.y * 4 * sizeof(float); }

}  // namespace voltra::render
