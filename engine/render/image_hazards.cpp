#include "render/image_hazards.hpp"

namespace voltra::render {
namespace {

// What an image of unknown history may have seen: every stage and write voltra records.
const gpu::Access kAnyEarlierUse{vk::PipelineStageFlagBits2::eComputeShader | vk::PipelineStageFlagBits2::eCopy |
                                     vk::PipelineStageFlagBits2::eClear |
                                     vk::PipelineStageFlagBits2::eColorAttachmentOutput |
                                     vk::PipelineStageFlagBits2::eFragmentShader,
                                 vk::AccessFlagBits2::eShaderWrite | vk::AccessFlagBits2::eTransferWrite |
                                     vk::AccessFlagBits2::eColorAttachmentWrite};

gpu::Access combined(gpu::Access a, gpu::Access b) { return {a.stage | b.stage, a.access | b.access}; }

}  // namespace

void ImageHazards::order(const vk::raii::CommandBuffer& cmd, const std::vector<ImageUse>& uses) {
  for (const ImageUse& use : uses) {
    const VkImage key = use.image->handle();
    auto found = states_.find(key);
    const bool known = found != states_.end();
    const State state = known ? found->second : State{kAnyEarlierUse, gpu::access::kNone};
    // A write (or a layout change) waits for the last write and every read since; a read
    // for the last write.
    const bool relayout = use.discard || !known || state.layout != use.layout;
    const gpu::Access before = use.writes || relayout ? combined(state.lastWrite, state.readsSince) : state.lastWrite;
    const vk::ImageLayout from = use.discard || !known ? vk::ImageLayout::eUndefined : state.layout;
    gpu::imageBarrier(cmd, use.image->handle(), from, use.layout, before, use.access);
    State& next = states_[key];
    if (use.writes || relayout) {
      next = State{use.writes ? use.access : combined(state.lastWrite, use.access), gpu::access::kNone, use.layout};
      if (!use.writes) next.readsSince = use.access;
    } else {
      next.lastWrite = state.lastWrite;
      next.readsSince = combined(state.readsSince, use.access);
    }
  }
}

}  // namespace voltra::render
