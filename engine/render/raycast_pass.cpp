#include "render/raycast_pass.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "render/device_volume.hpp"
#include "render/transfer_table.hpp"
#include "shaders/raycast_comp.spv.h"
#include "volume/transfer_ramps.hpp"

namespace voltra::render {

RaycastPass::RaycastPass(gpu::Context& context, const RaycastVariant& variant, const SceneResources& resources,
                         const FrameTargets& targets, const GeometryLayer* layer, const MaskImage* highlight,
                         const MaskImage* selection)
    : variant_(variant),
      resources_(resources),
      targets_(targets),
      layer_(layer),
      highlight_(highlight),
      selection_(selection),
      interface_(
          context,
          [&] {
            using vk::DescriptorType;
            const auto stage = vk::ShaderStageFlagBits::eCompute;
            return gpu::ShaderInterfaceDesc{
                .name = "raycast",
                .bindings = {{shader::kBindingParams, DescriptorType::eUniformBuffer, 1, stage},
                             {shader::kBindingAtlas, DescriptorType::eCombinedImageSampler, 1, stage},
                             {shader::kBindingPageTable, DescriptorType::eStorageBuffer, 1, stage},
                             {shader::kBindingTransferLut, DescriptorType::eCombinedImageSampler, 1, stage},
                             {shader::kBindingColor, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingRayInfo, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingGradientAtlas, DescriptorType::eCombinedImageSampler, 1, stage},
                             {shader::kBindingPreintegrationTable, DescriptorType::eCombinedImageSampler, 1, stage},
                             {shader::kBindingTiles, DescriptorType::eStorageBuffer, 1, stage},
                             {shader::kBindingCornerAtlas8, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingCornerAtlas16, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingLayerColor, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingLayerMoments, DescriptorType::eStorageImage, 1, stage},
                             {shader::kBindingHighlightMask, DescriptorType::eCombinedImageSampler, 1, stage},
                             {shader::kBindingSelectionMask, DescriptorType::eCombinedImageSampler, 1, stage}}};
          }()),
      pipeline_(context, interface_,
                [&] {
                  gpu::ComputePipelineDesc desc{.name = "raycast " + std::string(nameOf(BlendMode(variant.mode))),
                                                .spirv = kRaycastCompSpirv,
                                                .localSize = {uint32_t(variant.tile.x), uint32_t(variant.tile.y), 1}};
                  auto& c = desc.constants;
                  c.setInt(shader::kSpecMode, variant.mode);
                  c.setBool(shader::kSpecShading, variant.shading);
                  c.setInt(shader::kSpecGradientSource, variant.gradientSource);
                  c.setBool(shader::kSpecJitter, variant.jitter);
                  c.setBool(shader::kSpecSkipping, variant.skipping);
                  c.setInt(shader::kSpecClassification, variant.classification);
                  c.setBool(shader::kSpecGradientOpacity, variant.gradientOpacity);
                  c.setBool(shader::kSpecPerspective, variant.perspective);
                  c.setBool(shader::kSpecHeadlight, variant.headlight);
                  c.setBool(shader::kSpecEarlyTermination, variant.earlyTermination);
                  c.setBool(shader::kSpecExactTransfer, variant.exactTransfer);
                  c.setInt(shader::kSpecAlphaRamps, variant.alphaRamps);
                  c.setInt(shader::kSpecColorRamps, variant.colorRamps);
                  c.setInt(shader::kSpecStepExponent, variant.stepExponent);
                  c.setInt(shader::kSpecShininessPower, variant.shininessPower);
                  c.setBool(shader::kSpecOccupancyParts, variant.occupancyParts);
                  c.setInt(shader::kSpecCornerBits, variant.cornerBits);
                  c.setBool(shader::kSpecWholeVolumeAtlas, variant.wholeVolumeAtlas);
                  c.setBool(shader::kSpecGeometryLayer, variant.geometryLayer);
                  c.setBool(shader::kSpecCrop, variant.crop);
                  c.setInt(shader::kSpecKeep, variant.keep);
                  c.setBool(shader::kSpecHighlight, variant.highlight);
                  c.setBool(shader::kSpecSelectionMask, variant.selectionMask);
                  return desc;
                }()),
      descriptors_(context, interface_),
      params_(context, sizeof(shader::RaycastParams), vk::BufferUsageFlagBits::eUniformBuffer,
              gpu::MemoryUsage::kUpload, "raycast parameters"),
      tiles_(
          context,
          [&] {
            const glm::ivec2 grid = tileGrid(targets.size(), variant.tile);
            return vk::DeviceSize(std::max(grid.x * grid.y, 1)) * sizeof(uint32_t);
          }(),
          vk::BufferUsageFlagBits::eStorageBuffer, gpu::MemoryUsage::kUpload, "raycast tile list") {
  static_assert(shader::kMaxRamps == kMaxTransferRamps, "the shader unrolls up to kMaxTransferRamps ramps");
  descriptors_.bindUniformBuffer(shader::kBindingParams, params_.handle());
  descriptors_.bindStorageBuffer(shader::kBindingTiles, tiles_.handle());
  descriptors_.bindStorageImage(shader::kBindingColor, targets.color().view());
  descriptors_.bindStorageImage(shader::kBindingRayInfo, targets.rayInfo().view());
  if (variant.geometryLayer && !layer) fail("raycast: the variant inserts a geometry layer, and none was given");
  if (variant.highlight && !highlight) fail("raycast: the variant highlights a neighbourhood, and no mask was given");
  if (variant.selectionMask && !selection) fail("raycast: the variant tests a selection's mask, and none was given");
  const bool readsLayer = variant.geometryLayer;
  descriptors_.bindStorageImage(shader::kBindingLayerColor,
                                (readsLayer ? layer->color() : targets.placeholder()).view());
  descriptors_.bindStorageImage(
      shader::kBindingLayerMoments,
      (readsLayer ? layer->moments() : targets.placeholder(GeometryLayer::kMomentsFormat)).view());
  bindResources();
}

void RaycastPass::bindResources() {
  const vk::Sampler tableSampler = resources_.tableSampler().handle();
  descriptors_.bindSampledImage(shader::kBindingTransferLut, resources_.transfer().image().view(), tableSampler);
  descriptors_.bindSampledImage(shader::kBindingPreintegrationTable, resources_.preintegration().image().view(),
                                tableSampler);
  const DeviceVolume& volume = resources_.volume();
  const vk::Sampler volumeSampler = resources_.volumeSampler().handle();
  descriptors_.bindStorageBuffer(shader::kBindingPageTable, volume.pageTable().handle());
  // Every binding is statically declared, so always bound, with an image of the type the
  // shader declares: the volume's placeholders stand in for the atlases it does not have.
  const DeviceVolume::Placeholders& placeholders = volume.placeholders();
  const int bits = variant_.cornerBits;
  descriptors_.bindStorageImage(shader::kBindingCornerAtlas8,
                                (bits == 8 ? volume.atlas(0) : *placeholders.corners8).view());
  descriptors_.bindStorageImage(shader::kBindingCornerAtlas16,
                                (bits == 16 ? volume.atlas(0) : *placeholders.corners16).view());
  const gpu::Image& sampled = bits != 0 ? *placeholders.sampled : volume.atlas(0);
  descriptors_.bindSampledImage(shader::kBindingAtlas, sampled.view(), volumeSampler);
  // Only pre-classified shading reads a second atlas.
  const gpu::Image& gradientAtlas = volume.atlasCount() > 1 ? volume.atlas(1) : sampled;
  descriptors_.bindSampledImage(shader::kBindingGradientAtlas, gradientAtlas.view(), volumeSampler);
  // Sampled with the volume's filter, so a nearest raycast tints whole voxels.
  descriptors_.bindSampledImage(shader::kBindingHighlightMask,
                                (variant_.highlight ? highlight_->image() : *placeholders.sampled).view(),
                                volumeSampler);
  descriptors_.bindSampledImage(shader::kBindingSelectionMask,
                                (variant_.selectionMask ? selection_->image() : *placeholders.sampled).view(),
                                volumeSampler);
}

void RaycastPass::setFrame(shader::RaycastParams params, const TileSet& tiles) {
  if (tiles.tiles.size() * sizeof(uint32_t) > tiles_.size() || tiles.tileSize != variant_.tile) {
    fail("tile list of ", tiles.tiles.size(), " tiles of ", tiles.tileSize.x, "x", tiles.tileSize.y,
         " does not fit the pass's image (tiles of ", variant_.tile.x, "x", variant_.tile.y, ")");
  }
  tileCount_ = uint32_t(tiles.tiles.size());
  params.tileCount = tileCount_;
  params_.write(std::span<const shader::RaycastParams>(&params, 1));
  tiles_.write(std::span<const uint32_t>(tiles.tiles));
}

std::vector<ImageUse> RaycastPass::uses() const {
  std::vector<ImageUse> uses = {{&targets_.color(), gpu::access::kComputeWrite, true},
                                {&targets_.rayInfo(), gpu::access::kComputeWrite, true}};
  if (variant_.geometryLayer) {
    uses.push_back({&layer_->color(), gpu::access::kComputeRead, false});
    uses.push_back({&layer_->moments(), gpu::access::kComputeRead, false});
  }
  return uses;
}

void RaycastPass::record(const vk::raii::CommandBuffer& cmd) const {
  // A row of at most 65535 groups (the smallest maxComputeWorkGroupCount Vulkan allows).
  constexpr uint32_t kRow = 65535;
  const uint32_t columns = std::min(tileCount_, kRow);
  const uint32_t rows = (tileCount_ + kRow - 1) / kRow;
  gpu::dispatch(cmd, pipeline_, descriptors_.handle(),
                {columns * uint32_t(variant_.tile.x), rows * uint32_t(variant_.tile.y), 1});
}

void RaycastPass::warmUp(gpu::CommandSubmitter& submitter) {
  shader::RaycastParams empty{};  // imageSize 0: every invocation returns at its bounds check
  TileSet one{.tileSize = variant_.tile, .grid = {1, 1}, .tiles = {packTile({0, 0})}};
  setFrame(empty, one);
  submitter.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    std::vector<const gpu::Image*> images = targets_.placeholders();
    images.insert(images.end(), {&targets_.color(), &targets_.rayInfo()});
    if (layer_) images.insert(images.end(), {&layer_->color(), &layer_->moments()});
    for (const gpu::Image* image : images) {
      gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral,
                        gpu::access::kNone, gpu::access::kComputeReadWrite);
    }
    record(cmd);
  });
}

}  // namespace voltra::render
