// The geometry layer's compute pass over a list of tiles (shaders/layer_composite.comp):
// resolves OIT back into the layer for the raycaster ("resolve"), or composites the layer
// over the background where no ray ran, or over the frame's colour ("composite").
#pragma once

#include <glm/glm.hpp>

#include "gpu/buffer.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "gpu/shader_interface.hpp"
#include "render/frame_pass.hpp"
#include "render/frame_targets.hpp"
#include "render/geometry_layer.hpp"
#include "render/screen_tiles.hpp"

namespace voltra::render {

enum class LayerTarget { kLayer, kOverBackground, kOverFrame };

class LayerCompositePass : public FramePass {
 public:
  // `resolve`: the layer holds OIT's accumulation and revealage.
  LayerCompositePass(gpu::Context& context, const GeometryLayer& layer, const FrameTargets& frame, bool resolve,
                     LayerTarget target, glm::ivec2 tile);

  // The tiles to run (all of them for kLayer and kOverFrame) and the background.
  void setFrame(const TileSet& tiles, glm::dvec4 background);

  std::string_view name() const override { return target_ == LayerTarget::kLayer ? "resolve" : "composite"; }
  std::vector<ImageUse> uses() const override;
  void record(const vk::raii::CommandBuffer& cmd) const override;
  // An empty dispatch at load time, so that the driver's compilation is not in the first frame.
  void warmUp(gpu::CommandSubmitter& submitter);

 private:
  const GeometryLayer& layer_;
  const FrameTargets& frame_;
  bool resolve_;
  LayerTarget target_;
  glm::ivec2 tile_;
  gpu::ShaderInterface interface_;
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet descriptors_;
  gpu::Buffer tiles_;
  uint32_t tileCount_ = 0;
  glm::vec4 background_{0.0f};
};

}  // namespace voltra::render
