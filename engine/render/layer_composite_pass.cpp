#include "render/layer_composite_pass.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "shaders/layer_composite_comp.spv.h"
#include "shared/layer_composite_params.h"

namespace voltra::render {
namespace {

int shaderTarget(LayerTarget target) {
  switch (target) {
    case LayerTarget::kLayer: return shader::kLayerTargetLayer;
    case LayerTarget::kOverBackground: return shader::kLayerTargetOverBackground;
    case LayerTarget::kOverFrame: return shader::kLayerTargetOverFrame;
  }
  return shader::kLayerTargetOverBackground;
}

}  // namespace

LayerCompositePass::LayerCompositePass(gpu::Context& context, const GeometryLayer& layer, const FrameTargets& frame,
                                       bool resolve, LayerTarget target, glm::ivec2 tile)
    : layer_(layer),
      frame_(frame),
      resolve_(resolve),
      target_(target),
      tile_(tile),
      interface_(context,
                 [&] {
                   using vk::DescriptorType;
                   const auto stage = vk::ShaderStageFlagBits::eCompute;
                   return gpu::ShaderInterfaceDesc{
                       .name = "layer composite",
                       .bindings = {{shader::kLayerBindingColor, DescriptorType::eStorageImage, 1, stage},
                                    {shader::kLayerBindingRevealage, DescriptorType::eStorageImage, 1, stage},
                                    {shader::kLayerBindingFrame, DescriptorType::eStorageImage, 1, stage},
                                    {shader::kLayerBindingTiles, DescriptorType::eStorageBuffer, 1, stage}},
                       .pushConstantStages = stage,
                       .pushConstantBytes = sizeof(shader::LayerCompositeConstants)};
                 }()),
      pipeline_(context, interface_,
                [&] {
                  gpu::ComputePipelineDesc desc{.name = std::string(name()),
                                                .spirv = kLayerCompositeCompSpirv,
                                                .localSize = {uint32_t(tile.x), uint32_t(tile.y), 1}};
                  desc.constants.setBool(shader::kLayerSpecResolve, resolve);
                  desc.constants.setInt(shader::kLayerSpecTarget, shaderTarget(target));
                  return desc;
                }()),
      descriptors_(context, interface_),
      tiles_(
          context,
          [&] {
            const glm::ivec2 grid = tileGrid(frame.size(), tile);
            return vk::DeviceSize(std::max(grid.x * grid.y, 1)) * sizeof(uint32_t);
          }(),
          vk::BufferUsageFlagBits::eStorageBuffer, gpu::MemoryUsage::kUpload, "layer composite tiles") {
  if (resolve && !layer.oit()) fail("layer composite: a resolve needs an OIT layer");
  descriptors_.bindStorageImage(shader::kLayerBindingColor, layer.color().view());
  descriptors_.bindStorageImage(
      shader::kLayerBindingRevealage,
      layer.oit() ? layer.revealage()->view() : frame.placeholder(GeometryLayer::kRevealageFormat).view());
  descriptors_.bindStorageImage(shader::kLayerBindingFrame, frame.color().view());
  descriptors_.bindStorageBuffer(shader::kLayerBindingTiles, tiles_.handle());
}

void LayerCompositePass::setFrame(const TileSet& tiles, glm::dvec4 background) {
  if (tiles.tiles.size() * sizeof(uint32_t) > tiles_.size() || tiles.tileSize != tile_) {
    fail("layer composite: a tile list of ", tiles.tiles.size(), " tiles does not fit the pass");
  }
  tileCount_ = uint32_t(tiles.tiles.size());
  background_ = glm::vec4(background);
  tiles_.write(std::span<const uint32_t>(tiles.tiles));
}

std::vector<ImageUse> LayerCompositePass::uses() const {
  std::vector<ImageUse> uses;
  // The shader's layer binding is read-write (the resolve writes it back): a write to the
  // synchronization's eyes, whatever the target.
  uses.push_back({&layer_.color(), gpu::access::kComputeReadWrite, true});
  if (resolve_) uses.push_back({layer_.revealage(), gpu::access::kComputeRead, false});
  // The frame's colour binding is read-write in the shader whatever the target (the
  // specialization removes the access, the synchronization does not know it).
  uses.push_back({&frame_.color(), gpu::access::kComputeReadWrite, true});
  return uses;
}

void LayerCompositePass::record(const vk::raii::CommandBuffer& cmd) const {
  if (tileCount_ == 0) return;
  const shader::LayerCompositeConstants constants{
      .background = background_, .imageSize = frame_.size(), .tileCount = tileCount_, .pad = 0};
  // A row of at most 65535 groups (the smallest maxComputeWorkGroupCount Vulkan allows).
  constexpr uint32_t kRow = 65535;
  const uint32_t columns = std::min(tileCount_, kRow);
  const uint32_t rows = (tileCount_ + kRow - 1) / kRow;
  gpu::dispatch(cmd, pipeline_, descriptors_.handle(), {columns * uint32_t(tile_.x), rows * uint32_t(tile_.y), 1},
                gpu::asBytes(constants));
}

void LayerCompositePass::warmUp(gpu::CommandSubmitter& submitter) {
  const TileSet none{.tileSize = tile_, .grid = {1, 1}, .tiles = {packTile({0xffff, 0xffff})}};
  setFrame(none, glm::dvec4(0.0));
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    std::vector<const gpu::Image*> images = layer_.images();
    images.push_back(&frame_.color());
    if (!layer_.oit()) images.push_back(&frame_.placeholder(GeometryLayer::kRevealageFormat));
    for (const gpu::Image* image : images) {
      gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral,
                        gpu::access::kNone, gpu::access::kComputeReadWrite);
    }
    record(cmd);
  });
}

}  // namespace voltra::render
