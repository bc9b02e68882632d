// The line pass: the scene's polylines as segments (two vertices each, carrying the
// segment's tangent), and a transition's trajectories generated on the device after them,
// drawn by shaders/line.vert and a fragment stage for the target, lit by the corrected
// Zoeckler terms (shaders/lib/line_lighting.glsl).
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/shader_interface.hpp"
#include "plan/transition_plan.hpp"
#include "render/frame_pass.hpp"
#include "render/geometry_output.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

struct LineVertex {
  glm::vec3 position;  // world
  glm::vec3 tangent;   // the segment's, unit
  glm::vec4 color;     // straight RGBA
};

// Two vertices per segment, coloured by plan/line_colors.hpp; zero-length segments (no
// tangent, nothing to rasterize) are left out.
std::vector<LineVertex> lineVertices(const Scene& scene, const Volume& volume);

class LinePass : public FramePass {
 public:
  // With a transition, its trajectories follow the scene's lines (written on the device).
  LinePass(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene, const Volume& volume,
           const GeometryTarget& target, const TransitionModel* transition = nullptr);

  void setFrame(const shader::GeometryParams& params);
  // A new classification: lines coloured by value take the new colours, and the trajectories
  // are the new transition model's (its neighbourhood among the voxels now animated).
  void reclassify(const Scene& scene, const Volume& volume, const TransitionModel* transition);
  std::size_t segmentCount() const { return (staticVertices_ + trajectoryVertices_) / 2; }

  std::string_view name() const override { return "lines"; }
  std::vector<ImageUse> uses() const override { return target_.uses(); }
  void record(const vk::raii::CommandBuffer& cmd) const override;

 private:
  // Writes the scene's lines and the transition's trajectories after them.
  void fill(const Scene& scene, const Volume& volume, const TransitionModel* transition);

  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  GeometryTarget target_;
  float width_;
  gpu::ShaderInterface interface_;
  gpu::GraphicsPipeline pipeline_;
  gpu::DescriptorSet descriptors_;
  gpu::Buffer params_;
  uint32_t staticVertices_ = 0;      // the scene's lines, from vertex 0
  uint32_t trajectoryVertices_ = 0;  // then the transition's trajectories
  std::unique_ptr<gpu::Buffer> vertices_;
};

}  // namespace voltra::render
