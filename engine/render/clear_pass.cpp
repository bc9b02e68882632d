#include "render/clear_pass.hpp"

#include <array>
#include <limits>

#include "gpu/commands.hpp"

namespace voltra::render {

void ClearPass::setFrame(glm::dvec4 background, bool everyTileRuns) {
  missColor_ = glm::vec4(glm::dvec3(background) * background.a, background.a);
  clear_ = !everyTileRuns;
}

std::vector<ImageUse> ClearPass::uses() const {
  const gpu::Access clearWrite{vk::PipelineStageFlagBits2::eClear, vk::AccessFlagBits2::eTransferWrite};
  return {{&targets_.color(), clearWrite, true, true}, {&targets_.rayInfo(), clearWrite, true, true}};
}

void ClearPass::record(const vk::raii::CommandBuffer& cmd) const {
  if (!clear_) return;
  const vk::ClearColorValue missColor(std::array<float, 4>{missColor_.r, missColor_.g, missColor_.b, missColor_.a});
  const vk::ClearColorValue missInfo(std::array<float, 4>{std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f});
  cmd.clearColorImage(targets_.color().handle(), vk::ImageLayout::eGeneral, missColor, gpu::Image::wholeColorRange());
  cmd.clearColorImage(targets_.rayInfo().handle(), vk::ImageLayout::eGeneral, missInfo, gpu::Image::wholeColorRange());
}

}  // namespace voltra::render
