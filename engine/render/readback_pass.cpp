#include "render/readback_pass.hpp"

#include <cstring>

#include "gpu/commands.hpp"

namespace voltra::render {

ReadbackPass::ReadbackPass(gpu::Context& context, const FrameTargets& targets)
    : targets_(targets),
      color_(context, targets.bytes(), vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUsage::kReadback,
             "colour readback"),
      rayInfo_(context, targets.bytes(), vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUsage::kReadback,
               "ray info readback") {}

std::vector<ImageUse> ReadbackPass::uses() const {
  const vk::ImageLayout source = vk::ImageLayout::eTransferSrcOptimal;
  return {{&targets_.color(), gpu::access::kTransferRead, false, false, source},
          {&targets_.rayInfo(), gpu::access::kTransferRead, false, false, source}};
}

void ReadbackPass::record(const vk::raii::CommandBuffer& cmd) const {
  const glm::ivec2 size = targets_.size();
  const vk::BufferImageCopy copy{.imageSubresource = {.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1},
                                 .imageExtent = {uint32_t(size.x), uint32_t(size.y), 1}};
  for (auto [image, buffer] : {std::pair{&targets_.color(), &color_}, std::pair{&targets_.rayInfo(), &rayInfo_}}) {
    cmd.copyImageToBuffer(image->handle(), vk::ImageLayout::eTransferSrcOptimal, buffer->handle(), copy);
    gpu::bufferBarrier(cmd, buffer->handle(), gpu::access::kTransferWrite, gpu::access::kHostRead);
  }
}

void ReadbackPass::read(Frame& frame) {
  const std::size_t floats = std::size_t(targets_.size().x) * targets_.size().y * 4;
  frame.width = targets_.size().x;
  frame.height = targets_.size().y;
  frame.rgba.resize(floats);
  frame.rayInfo.resize(floats);
  std::memcpy(frame.rgba.data(), color_.mapped().data(), floats * sizeof(float));
  std::memcpy(frame.rayInfo.data(), rayInfo_.mapped().data(), floats * sizeof(float));
}

}  // namespace voltra::render
