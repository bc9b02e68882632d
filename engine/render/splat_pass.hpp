// The splat pass: one point sprite per splatted voxel (plan/splat_set.hpp), drawn by the
// graphics pipeline of shaders/splat.vert and a fragment stage for its target (the geometry
// layer, an OIT layer, or over the raycast), in index order or back to front. In a
// transition (trajectory degree > 0) shaders/splat_transition.vert places each splat on
// its trajectory, and a frame draws the range of the splat list in motion or at rest: those
// at rest in the 2D histogram as stacks where the scene allows (plan/splat_stacks.hpp,
// shaders/splat_stack.vert), else reusing the arrived of the frames before where it can
// (render/arrived_splats.hpp).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "anim/transition.hpp"
#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/sampler.hpp"
#include "gpu/shader_interface.hpp"
#include "plan/splat_set.hpp"
#include "plan/splat_stacks.hpp"
#include "plan/splat_subset.hpp"
#include "render/arrived_splats.hpp"
#include "render/frame_pass.hpp"
#include "render/geometry_output.hpp"
#include "render/mask_image.hpp"
#include "render/transfer_table.hpp"
#include "scene/scene.hpp"

namespace voltra::render {

class SplatPass : public FramePass {
 public:
  // `trajectoryDegree`: 0 for splats at their voxels, else a transition's Bezier degree;
  // a transition's splats read `highlight` (its neighbourhood, empty without the key).
  SplatPass(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene, const TransferTable& table,
            const gpu::Sampler& tableSampler, const GeometryTarget& target, int trajectoryDegree = 0,
            const MaskImage* highlight = nullptr);

  // The splats to draw (after a classification change too); in a transition with their
  // destinations and departure positions (`levels` of them), in the same order, and the
  // stacks of those at rest in the histogram where the scene stacks them.
  void setSplats(const SplatSet& splats, const std::vector<shader::TransitionRecord>& transition = {}, int levels = 0,
                 const SplatStacks& stacks = {});
  // A transition's frame: the records `drawn`, of which the first `atDestination` have
  // arrived (anim::TransitionState), t_a per departure position, and with stacks, the
  // records of the drawn range they stand for and their members among them.
  void setTransitionFrame(anim::RecordRange drawn, uint64_t atDestination, const std::vector<float>& positionParameters,
                          const StackFrame& stacks = {});
  // A new splats.budget (none: every splat). A pass built without one takes only a budget
  // its list fits (its pipeline has no subset stage).
  void setBudget(std::optional<int> budget);
  // The frame's parameters; with `blend: sorted` the splats' back-to-front order for its camera.
  void setFrame(const shader::GeometryParams& params);
  // The splats of the frame's drawn range; under a budget, those of its subset (and the
  // records stacks stand for, which stacks draw whole).
  std::size_t splatCount() const;
  // Of those, the arrived splats the frame takes from the frames before instead of drawing.
  std::size_t splatsReused() const { return arrivedPlan_.reused(); }
  // The points drawn for stacks (each standing for its members at rest).
  std::size_t stacksDrawn() const { return stacksDrawn_; }

  std::string_view name() const override { return "splats"; }
  std::vector<ImageUse> uses() const override;
  void record(const vk::raii::CommandBuffer& cmd) const override;

 private:
  // Inside a RenderingScope: records [first, first + count) one by one; the stacks drawn.
  void drawRecords(const vk::raii::CommandBuffer& cmd, uint64_t first, uint64_t count) const;
  void drawStacks(const vk::raii::CommandBuffer& cmd) const;
  void recordWithArrived(const vk::raii::CommandBuffer& cmd) const;
  // The budget's subset of the list, and its index buffer (unsorted).
  void buildSubset();

  gpu::Context& context_;
  gpu::CommandSubmitter& submitter_;
  GeometryTarget target_;
  int trajectoryDegree_;
  const gpu::Sampler& tableSampler_;
  const MaskImage* highlight_;
  bool sorted_;
  bool perspective_;
  gpu::ShaderInterface interface_;
  gpu::GraphicsPipeline pipeline_;
  bool stacked_;                                        // splats at rest drawn as stacks
  std::optional<gpu::GraphicsPipeline> stackPipeline_;  // only where they are
  gpu::DescriptorSet descriptors_;
  gpu::Buffer params_;
  std::vector<shader::SplatRecord> splats_;  // for the per-frame sort
  bool subsetStage_;                         // the pipeline compensates opacity (a budget at build)
  std::optional<int> budget_;                // splats.budget
  SplatSubset subset_;                       // of the list: all where it fits the budget
  SubsetRecords subsetRecords_;              // the subset's records (a subset only)
  std::unique_ptr<gpu::Buffer> vertices_;
  std::unique_ptr<gpu::Buffer> order_;               // back-to-front indices (sorted only)
  std::unique_ptr<gpu::Buffer> subsetIndices_;       // the subset's records (a subset, unsorted)
  std::unique_ptr<gpu::Buffer> transition_;          // TransitionRecords (transition only)
  std::unique_ptr<gpu::Buffer> positionParameters_;  // t_a per departure position (transition only)
  std::unique_ptr<gpu::Buffer> stackRecords_;        // StackRecords (stacked only)
  std::unique_ptr<gpu::Buffer> stackMembers_;        // per stack, its members at rest this frame
  uint64_t stackCount_ = 0;                          // stacks in stackRecords_
  uint64_t stacksDrawn_ = 0;
  anim::RecordRange stackedRecords_;  // the records of the drawn range they stand for
  uint64_t drawFirst_ = 0;
  uint64_t drawCount_ = 0;
  uint64_t atDestination_ = 0;  // of them, the first this many have arrived
  bool reuseArrived_;           // splats drawn into a layer, blended in list order
  ArrivedSplats arrived_;
  ArrivedPlan arrivedPlan_;
  std::unique_ptr<GeometryLayer> arrivedLayer_;  // the arrived splats' layer, made at the first use
};

}  // namespace voltra::render
