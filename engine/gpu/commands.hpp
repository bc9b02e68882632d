// One primitive for all GPU work: record into a fresh primary command buffer, submit on
// the context's queue, wait for the fence. Uploads, frames, read-back and tests use it.
#pragma once

#include <chrono>
#include <functional>

#include "gpu/vk.hpp"

namespace voltra::gpu {

class Context;

class CommandSubmitter {
 public:
  explicit CommandSubmitter(Context& context);

  // Runs `record`, submits and waits. A device that does not finish within `timeout`
  // is an error (never a hang), as is a lost device.
  void submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record,
                     std::chrono::seconds timeout = std::chrono::seconds(600));

 private:
  Context& context_;
  vk::raii::CommandPool pool_{nullptr};
  vk::raii::Fence fence_{nullptr};
};

// Narrow barriers: name the stages and accesses on both sides.
struct Access {
  vk::PipelineStageFlags2 stage;
  vk::AccessFlags2 access;
};

namespace access {
inline constexpr Access kNone{vk::PipelineStageFlagBits2::eNone, vk::AccessFlagBits2::eNone};
inline constexpr Access kTransferWrite{vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite};
inline constexpr Access kTransferRead{vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferRead};
inline constexpr Access kComputeRead{vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderRead};
inline constexpr Access kComputeWrite{vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderWrite};
inline constexpr Access kComputeReadWrite{vk::PipelineStageFlagBits2::eComputeShader,
                                          vk::AccessFlagBits2::eShaderRead | vk::AccessFlagBits2::eShaderWrite};
inline constexpr Access kHostRead{vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead};
}  // namespace access

void imageBarrier(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageLayout oldLayout,
                  vk::ImageLayout newLayout, Access before, Access after);
void bufferBarrier(const vk::raii::CommandBuffer& cmd, vk::Buffer buffer, Access before, Access after);

}  // namespace voltra::gpu
