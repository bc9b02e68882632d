#include "render/clear_pass.hpp"

#include <array>
#include <limits>

#include "gpu/commands.hpp"

namespace voltra::render {

void ClearPass::setFrame(glm::dvec4 background, bool everyTileRuns) {
  missColor_ = glm::vec4(glm::dvec3(background) * background.a, background.a);
  clear_ = !everyTileRuns;
}

void ClearPass::record(const vk::raii::CommandBuffer& cmd) const {
  // The last frame's contents are discarded, after its writes and read-back copies are done.
  const gpu::Access lastUse{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eCopy,
                            vk::AccessFlagBits2::eShaderWrite};
  const gpu::Access firstUse{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eClear,
                             vk::AccessFlagBits2::eShaderWrite | vk::AccessFlagBits2::eTransferWrite};
  const gpu::Image* targets[] = {&targets_.color(), &targets_.rayInfo()};
  for (const gpu::Image* image : targets) {
    gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, lastUse, firstUse);
  }
  if (!clear_) return;
  const vk::ClearColorValue missColor(std::array<float, 4>{missColor_.r, missColor_.g, missColor_.b, missColor_.a});
  const vk::ClearColorValue missInfo(std::array<float, 4>{std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f});
  cmd.clearColorImage(targets_.color().handle(), vk::ImageLayout::eGeneral, missColor, gpu::Image::wholeColorRange());
  cmd.clearColorImage(targets_.rayInfo().handle(), vk::ImageLayout::eGeneral, missInfo, gpu::Image::wholeColorRange());
  const gpu::Access clearWrite{vk::PipelineStageFlagBits2::eClear, vk::AccessFlagBits2::eTransferWrite};
  for (const gpu::Image* image : targets) {
    gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral, clearWrite,
                      gpu::access::kComputeWrite);
  }
}

}  // namespace voltra::render
