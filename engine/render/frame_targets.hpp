// The images a frame renders into: colour (premultiplied RGBA over the background) and
// ray info (per pixel: termination depth from the eye, samples taken), both RGBA32F,
// written by the raycaster as storage images and read by later passes; the colour is also
// a colour attachment for splats and lines drawn over the raycast.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/context.hpp"
#include "gpu/image.hpp"

namespace voltra::render {

class FrameTargets {
 public:
  // Of the colour and the ray info; splats and lines composited "over" blend into it.
  static constexpr vk::Format kFormat = vk::Format::eR32G32B32A32Sfloat;

  FrameTargets(gpu::Context& context, glm::ivec2 size);

  glm::ivec2 size() const { return size_; }
  const gpu::Image& color() const { return color_; }
  const gpu::Image& rayInfo() const { return rayInfo_; }
  // A 1x1 storage image of `format` (RGBA32F, RG32F or R32F) for bindings a variant
  // declares but never reads: the shader's format qualifier must match the view's.
  const gpu::Image& placeholder(vk::Format format = vk::Format::eR32G32B32A32Sfloat) const;
  std::vector<const gpu::Image*> placeholders() const;
  // Bytes of one target's pixels.
  vk::DeviceSize bytes() const;

 private:
  glm::ivec2 size_;
  gpu::Image color_;
  gpu::Image rayInfo_;
  std::array<gpu::Image, 3> placeholders_;
};

}  // namespace voltra::render
