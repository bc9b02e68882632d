#include "render/frame_targets.hpp"

namespace voltra::render {
namespace {

gpu::ImageDesc targetDesc(glm::ivec2 size, const char* name) {
  return {.type = vk::ImageType::e2D,
          .format = vk::Format::eR32G32B32A32Sfloat,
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
      placeholder_(context, targetDesc({1, 1}, "placeholder target")) {}

vk::DeviceSize FrameTargets::bytes() const { return vk::DeviceSize(size_.x) * size_.y * 4 * sizeof(float); }

}  // namespace voltra::render
