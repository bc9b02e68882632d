// The frame's first pass: discards what the last frame (or a warm-up) left in the targets,
// and where the raycaster will not run every tile, clears them to what a ray that misses
// the volume writes (the background, premultiplied; infinite depth, no samples).
#pragma once

#include <glm/glm.hpp>

#include "render/frame_pass.hpp"
#include "render/frame_targets.hpp"

namespace voltra::render {

class ClearPass : public FramePass {
 public:
  explicit ClearPass(const FrameTargets& targets) : targets_(targets) {}

  // `background`: straight RGBA; `everyTileRuns`: no pixel is left to the clear.
  void setFrame(glm::dvec4 background, bool everyTileRuns);

  std::string_view name() const override { return "clear"; }
  std::vector<ImageUse> uses() const override;
  void record(const vk::raii::CommandBuffer& cmd) const override;

 private:
  const FrameTargets& targets_;
  glm::vec4 missColor_{0.0f};
  bool clear_ = true;
};

}  // namespace voltra::render
