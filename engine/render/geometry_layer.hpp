// The geometry layer: what splats and lines draw before the raycast meets them (compositing
// "in_ray"), or what weighted blended OIT accumulates: premultiplied colour (or OIT's
// weighted sum), depth moments (sum of alpha depth, sum of alpha) and, for OIT, the
// revealage. Float colour attachments of as many channels as they hold (RGBA, RG, R: each
// channel is blended per fragment), read by compute passes as storage images.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "render/image_hazards.hpp"

namespace voltra::render {

class GeometryLayer {
 public:
  static constexpr vk::Format kColorFormat = vk::Format::eR32G32B32A32Sfloat;
  static constexpr vk::Format kMomentsFormat = vk::Format::eR32G32Sfloat;
  static constexpr vk::Format kRevealageFormat = vk::Format::eR32Sfloat;

  GeometryLayer(gpu::Context& context, glm::ivec2 size, bool oit);

  const gpu::Image& color() const { return color_; }  // or OIT's accumulation
  const gpu::Image& moments() const { return moments_; }
  const gpu::Image* revealage() const { return revealage_.get(); }  // OIT only
  bool oit() const { return revealage_ != nullptr; }
  glm::ivec2 size() const { return size_; }
  // The images, for a pass's uses.
  std::vector<const gpu::Image*> images() const;

 private:
  glm::ivec2 size_;
  gpu::Image color_;
  gpu::Image moments_;
  std::unique_ptr<gpu::Image> revealage_;
};

}  // namespace voltra::render
