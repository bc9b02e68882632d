// The raycasting pass: the compute pipeline of one variant of shaders/raycast.comp (its
// specialization constants: plan/raycast_variant.hpp), its descriptors, its parameter
// block and the list of image tiles it runs, one workgroup each.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "plan/raycast_variant.hpp"
#include "render/frame_pass.hpp"
#include "render/frame_targets.hpp"
#include "render/geometry_layer.hpp"
#include "render/mask_image.hpp"
#include "render/scene_resources.hpp"
#include "render/screen_tiles.hpp"
#include "shared/raycast_params.h"

namespace voltra::render {

class RaycastPass : public FramePass {
 public:
  // `layer`: the geometry layer the variant inserts (variant.geometryLayer), else null.
  RaycastPass(gpu::Context& context, const RaycastVariant& variant, const SceneResources& resources,
              const FrameTargets& targets, const GeometryLayer* layer, const MaskImage* highlight,
              const MaskImage* selection);

  const RaycastVariant& variant() const { return variant_; }
  // Points the descriptors at the volume's current atlases and page table and at the
  // current tables (new images after the device volume re-packs or a table is resized).
  void bindResources();
  // The frame's parameters and the tiles it runs (one workgroup each).
  void setFrame(shader::RaycastParams params, const TileSet& tiles);

  std::string_view name() const override { return "raycast"; }
  std::vector<ImageUse> uses() const override;
  void record(const vk::raii::CommandBuffer& cmd) const override;
  // LLVM-based drivers compile at the first dispatch: one empty dispatch at load time keeps
  // that out of the first frame.
  void warmUp(gpu::CommandSubmitter& submitter);

 private:
  RaycastVariant variant_;
  const SceneResources& resources_;
  const FrameTargets& targets_;
  const GeometryLayer* layer_;
  const MaskImage* highlight_;  // variant.highlight: the neighbourhood's mask
  const MaskImage* selection_;  // variant.selectionMask: animation.select's sphere and box
  gpu::ShaderInterface interface_;
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet descriptors_;
  gpu::Buffer params_;
  gpu::Buffer tiles_;
  uint32_t tileCount_ = 0;
};

}  // namespace voltra::render
