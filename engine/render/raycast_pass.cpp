#include "render/raycast_pass.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "render/device_volume.hpp"
#include "render/transfer_table.hpp"
#include "volume/empty_space.hpp"
#include "shaders/raycast_comp.spv.h"

namespace voltra::render {
namespace {

glm::vec4 toVec4(glm::dvec3 v, double w = 0.0) { return glm::vec4(glm::dvec4(v, w)); }

}  // namespace

RaycastVariant raycastVariant(const Scene& scene, const TransferRamps* ramps) {
  RaycastVariant variant;
  variant.mode = static_cast<int>(scene.mode);
  const bool surfaceModes = scene.mode == BlendMode::kComposite || scene.mode == BlendMode::kIsosurface;
  variant.shading = surfaceModes && scene.shading.enabled;
  variant.gradientOpacity = scene.mode == BlendMode::kComposite && scene.gradientOpacity > 0.0;
  if (variant.shading || variant.gradientOpacity) {
    variant.gradientSource = scene.gradient == GradientMethod::kStored ? shader::kGradientStored : shader::kGradientOnTheFly;
  }
  const double shininess = scene.shading.shininess;
  if (variant.shading && shininess >= 1.0 && shininess <= 255.0 && shininess == std::floor(shininess)) {
    variant.shininessPower = int(shininess);
  }
  variant.jitter = scene.jitter;
  variant.skipping = scene.emptySpaceSkipping;
  variant.classification = static_cast<int>(scene.classification);
  variant.perspective = scene.camera.projection == Projection::kPerspective;
  variant.headlight = scene.light.headlight;
  variant.earlyTermination = scene.earlyTermination.has_value();
  variant.tile = scene.tile;
  variant.occupancyParts = pageTableHoldsParts(scene.brickSize.value_or(32));
  if (ramps) {
    variant.exactTransfer = true;
    variant.alphaRamps = rampCapacity(int(ramps->alpha.size()));
    variant.colorRamps = rampCapacity(int(ramps->color.size()));
    variant.stepExponent = ramps->stepExponent;
  }
  return variant;
}

RaycastPass::RaycastPass(gpu::Context& context, const RaycastVariant& variant, const RaycastInputs& inputs)
    : variant_(variant),
      inputs_(inputs),
      pipeline_(context,
                [&] {
                  using vk::DescriptorType;
                  const auto stage = vk::ShaderStageFlagBits::eCompute;
                  gpu::ComputePipelineDesc desc{.name = "raycast " + std::to_string(variant.mode),
                                                .spirv = kRaycastCompSpirv,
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
                                                             {shader::kBindingCornerAtlas16, DescriptorType::eStorageImage, 1, stage}},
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
                  return desc;
                }()),
      descriptors_(context, pipeline_),
      params_(context, sizeof(shader::RaycastParams), vk::BufferUsageFlagBits::eUniformBuffer, gpu::MemoryUsage::kUpload,
              "raycast parameters"),
      tiles_(context, [&] {
               const vk::Extent3D extent = inputs.color->extent();
               const glm::ivec2 grid = tileGrid({int(extent.width), int(extent.height)}, variant.tile);
               return vk::DeviceSize(std::max(grid.x * grid.y, 1)) * sizeof(uint32_t);
             }(), vk::BufferUsageFlagBits::eStorageBuffer, gpu::MemoryUsage::kUpload, "raycast tile list") {
  static_assert(sizeof(shader::RaycastParams) % 16 == 0, "std140 block of vec4s");
  static_assert(shader::kMaxRamps == kMaxTransferRamps, "the shader unrolls up to kMaxTransferRamps ramps");
  descriptors_.bindUniformBuffer(shader::kBindingParams, params_.handle());
  descriptors_.bindStorageBuffer(shader::kBindingTiles, tiles_.handle());
  descriptors_.bindSampledImage(shader::kBindingTransferLut, inputs.transfer->image().view(), inputs.lutSampler->handle());
  descriptors_.bindSampledImage(shader::kBindingPreintegrationTable, inputs.preintegration->image().view(),
                                inputs.lutSampler->handle());
  descriptors_.bindStorageImage(shader::kBindingColor, inputs.color->view());
  descriptors_.bindStorageImage(shader::kBindingRayInfo, inputs.rayInfo->view());
  bindVolume(*inputs.volume);
}

void RaycastPass::bindVolume(const DeviceVolume& volume) {
  const vk::Sampler volumeSampler = inputs_.volumeSampler->handle();
  descriptors_.bindStorageBuffer(shader::kBindingPageTable, volume.pageTable().handle());
  // Every binding is statically declared, so always bound, with an image of the type the
  // shader declares: the volume's placeholders stand in for the atlases it does not have.
  const DeviceVolume::Placeholders& placeholders = volume.placeholders();
  const int bits = variant_.cornerBits;
  descriptors_.bindStorageImage(shader::kBindingCornerAtlas8, (bits == 8 ? volume.atlas(0) : *placeholders.corners8).view());
  descriptors_.bindStorageImage(shader::kBindingCornerAtlas16, (bits == 16 ? volume.atlas(0) : *placeholders.corners16).view());
  const gpu::Image& sampled = bits != 0 ? *placeholders.sampled : volume.atlas(0);
  descriptors_.bindSampledImage(shader::kBindingAtlas, sampled.view(), volumeSampler);
  // Only pre-classified shading reads a second atlas.
  const gpu::Image& gradientAtlas = volume.atlasCount() > 1 ? volume.atlas(1) : sampled;
  descriptors_.bindSampledImage(shader::kBindingGradientAtlas, gradientAtlas.view(), volumeSampler);
}

void RaycastPass::setFrame(shader::RaycastParams params, const TileSet& tiles) {
  if (tiles.tiles.size() * sizeof(uint32_t) > tiles_.size() || tiles.tileSize != variant_.tile) {
    fail("tile list of ", tiles.tiles.size(), " tiles of ", tiles.tileSize.x, "x", tiles.tileSize.y,
         " does not fit the pass's image (tiles of ", variant_.tile.x, "x", variant_.tile.y, ")");
  }
  tileCount_ = uint32_t(tiles.tiles.size());
  params.imageSize.z = int(tileCount_);
  params_.write(std::span<const shader::RaycastParams>(&params, 1));
  tiles_.write(std::span<const uint32_t>(tiles.tiles));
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
    for (const gpu::Image* image : {inputs_.color, inputs_.rayInfo}) {
      gpu::imageBarrier(cmd, image->handle(), vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, gpu::access::kNone,
                        gpu::access::kComputeWrite);
    }
    record(cmd);
  });
}

shader::RaycastParams makeRaycastParams(const ParamsInputs& in) {
  const Scene& scene = *in.scene;
  const RayGeometry& g = *in.geometry;
  shader::RaycastParams p{};
  p.origin = toVec4(g.shiftedOrigin, g.shift);
  p.forward = toVec4(g.forward);
  p.right = toVec4(g.right);
  p.up = toVec4(g.up);
  p.shiftedForward = toVec4(g.shift * g.forward);
  p.shiftedRight = toVec4(g.shift * g.right);
  p.shiftedUp = toVec4(g.shift * g.up);
  p.forwardWorld = toVec4(g.frame.forward);
  p.rightWorld = toVec4(g.frame.right);
  p.upWorld = toVec4(g.frame.up);
  p.lightWorld = toVec4(scene.light.direction);
  for (int row = 0; row < 3; ++row) {
    p.gradientToWorld[row] = toVec4({g.gradientToWorld[0][row], g.gradientToWorld[1][row], g.gradientToWorld[2][row]});
  }
  const glm::dvec2 pixels(scene.image.width, scene.image.height);
  p.projection = glm::vec4(glm::dvec4(2.0 * g.frame.halfExtent / pixels, 0.5 * pixels));
  p.imageSize = glm::ivec4(scene.image.width, scene.image.height, 0, 0);
  p.volumeDims = glm::ivec4(in.bricks->volumeDims, 0);
  p.brickGrid = glm::ivec4(in.bricks->grid, in.bricks->brickSize);
  p.atlasSlots = glm::ivec4(in.atlas->slotExtent, 0);
  p.atlasInvSize = glm::vec4(glm::dvec4(1.0 / glm::dvec3(in.atlas->extent()), double(in.bricks->apron)));
  p.window = glm::vec4(glm::dvec4(in.window.scale, in.window.lo, in.gradientDecode.x, in.gradientDecode.y));
  p.sampling = glm::vec4(glm::dvec4(g.stepWorld, g.voxelUnit, scene.earlyTermination.value_or(2.0), scene.iso));
  p.shading = glm::vec4(glm::dvec4(scene.shading.ka, scene.shading.kd, scene.shading.ks, scene.shading.shininess));
  p.background = glm::vec4(scene.image.background);
  p.lut = glm::vec4(glm::dvec4(in.lutCoordinates, in.preintegrationCoordinates));
  p.modulation = glm::vec4(float(scene.gradientOpacity), 0.0f, 0.0f, 0.0f);
  p.seed = glm::uvec4(scene.jitterSeed, 0, 0, 0);
  if (in.ramps) {
    const TransferRamps& ramps = *in.ramps;
    if (std::max(ramps.alpha.size(), ramps.color.size()) > std::size_t(shader::kMaxRamps)) {
      fail("transfer function of ", std::max(ramps.alpha.size(), ramps.color.size()), " ramps; the shader takes ",
           shader::kMaxRamps);
    }
    p.transferBase = glm::vec4(ramps.base);
    for (std::size_t i = 0; i < ramps.alpha.size(); ++i) {
      const TransferRamp& r = ramps.alpha[i];
      p.alphaRamps[i] = glm::vec4(glm::dvec4(r.start, r.rate, r.bias, r.delta.a));
    }
    for (std::size_t i = 0; i < ramps.color.size(); ++i) {
      const TransferRamp& r = ramps.color[i];
      p.colorRamps[i] = glm::vec4(glm::dvec4(r.start, r.rate, r.bias, 0.0));
      p.colorDeltas[i] = glm::vec4(glm::dvec4(glm::dvec3(r.delta), 0.0));
    }
  }
  return p;
}

}  // namespace voltra::render
