// One pass of a frame: records its commands, and the barriers that order them after the
// passes before it, into the frame's command buffer. The renderer runs a list of them
// (clear -> raycast -> read-back), timing each; a new pass joins the list without
// touching the others.
#pragma once

#include <string_view>

#include "gpu/vk.hpp"

namespace voltra::render {

class FramePass {
 public:
  virtual ~FramePass() = default;
  virtual std::string_view name() const = 0;
  virtual void record(const vk::raii::CommandBuffer& cmd) const = 0;
};

}  // namespace voltra::render
