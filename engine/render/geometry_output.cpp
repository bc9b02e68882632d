#include "render/geometry_output.hpp"

namespace voltra::render {
namespace {

const gpu::Access kAttachmentReadWrite{
    vk::PipelineStageFlagBits2::eColorAttachmentOutput,
    vk::AccessFlagBits2::eColorAttachmentRead | vk::AccessFlagBits2::eColorAttachmentWrite};
const gpu::Access kFragmentRead{vk::PipelineStageFlagBits2::eFragmentShader, vk::AccessFlagBits2::eShaderStorageRead};

}  // namespace

int GeometryTarget::shaderOutput() const {
  switch (output) {
    case GeometryOutput::kLayer: return shader::kGeometryOutputLayer;
    case GeometryOutput::kOit: return shader::kGeometryOutputOit;
    case GeometryOutput::kOver: return shader::kGeometryOutputOver;
  }
  return shader::kGeometryOutputLayer;
}

std::vector<gpu::ColorAttachment> GeometryTarget::attachments() const {
  using gpu::Blend;
  switch (output) {
    case GeometryOutput::kLayer:
      return {{GeometryLayer::kColorFormat, Blend::kPremultipliedOver},
              {GeometryLayer::kMomentsFormat, Blend::kAdditive}};
    case GeometryOutput::kOit:
      return {{GeometryLayer::kColorFormat, Blend::kAdditive},
              {GeometryLayer::kMomentsFormat, Blend::kAdditive},
              {GeometryLayer::kRevealageFormat, Blend::kTransmittance}};
    case GeometryOutput::kOver: return {{FrameTargets::kFormat, Blend::kPremultipliedOver}};
  }
  return {};
}

std::vector<gpu::RenderTarget> GeometryTarget::renderTargets() const {
  if (output == GeometryOutput::kOver) return {{.view = frame->color().view()}};
  std::vector<gpu::RenderTarget> targets = {{.view = layer->color().view(), .clear = clearsLayer},
                                            {.view = layer->moments().view(), .clear = clearsLayer}};
  // The revealage is a product of (1 - alpha): it starts at 1.
  if (layer->oit())
    targets.push_back({.view = layer->revealage()->view(), .clear = clearsLayer, .clearValue = {1, 1, 1, 1}});
  return targets;
}

std::vector<ImageUse> GeometryTarget::uses() const {
  if (output == GeometryOutput::kOver) {
    return {{&frame->color(), kAttachmentReadWrite, true}, {&frame->rayInfo(), kFragmentRead, false}};
  }
  std::vector<ImageUse> uses;
  for (const gpu::Image* image : layer->images()) uses.push_back({image, kAttachmentReadWrite, true, clearsLayer});
  return uses;
}

vk::Extent2D GeometryTarget::extent() const {
  const glm::ivec2 size = output == GeometryOutput::kOver ? frame->size() : layer->size();
  return {uint32_t(size.x), uint32_t(size.y)};
}

}  // namespace voltra::render
