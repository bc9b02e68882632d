// The frame's last pass in offscreen use: copies the targets into host-visible buffers,
// read once the frame's submission has finished. A viewer presents instead.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "render/frame.hpp"
#include "render/frame_pass.hpp"
#include "render/frame_targets.hpp"

namespace voltra::render {

class ReadbackPass : public FramePass {
 public:
  ReadbackPass(gpu::Context& context, const FrameTargets& targets);

  std::string_view name() const override { return "readback"; }
  std::vector<ImageUse> uses() const override;
  void record(const vk::raii::CommandBuffer& cmd) const override;
  // The copied pixels into frame.rgba and frame.rayInfo (after the submission finished).
  void read(Frame& frame);

 private:
  const FrameTargets& targets_;
  gpu::Buffer color_;
  gpu::Buffer rayInfo_;
};

}  // namespace voltra::render
