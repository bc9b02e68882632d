// One pass of a frame: declares what it does with which image (the renderer orders the
// passes by those uses, image_hazards.hpp) and records its commands into the frame's
// command buffer. The renderer runs a list of them (clear -> [splats, lines] -> raycast ->
// [composite] -> read-back), timing each; a new pass joins the list without touching the others.
#pragma once

#include <string_view>
#include <vector>

#include "gpu/vk.hpp"
#include "render/image_hazards.hpp"

namespace voltra::render {

class FramePass {
 public:
  virtual ~FramePass() = default;
  virtual std::string_view name() const = 0;
  // The images this pass reads or writes, and how (each in GENERAL layout).
  virtual std::vector<ImageUse> uses() const = 0;
  virtual void record(const vk::raii::CommandBuffer& cmd) const = 0;
};

}  // namespace voltra::render
