// The renderer of one scene: plans it (plan/scene_plan.hpp), builds what the plan says
// (scene resources, frame targets, the raycast pipeline of its variant, the splat and line
// passes where the scene has them), then renders frames as a list of named passes ordered by
// what each does with each image: clear -> [splats, lines] -> raycast -> [composite] ->
// read-back, each timed.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/timestamps.hpp"
#include "plan/classification_tables.hpp"
#include "plan/scene_plan.hpp"
#include "plan/transition_plan.hpp"
#include "render/clear_pass.hpp"
#include "render/frame.hpp"
#include "render/frame_targets.hpp"
#include "render/geometry_passes.hpp"
#include "render/image_hazards.hpp"
#include "render/mask_image.hpp"
#include "render/raycast_pass.hpp"
#include "render/readback_pass.hpp"
#include "render/scene_resources.hpp"
#include "render/screen_tiles.hpp"
#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

struct RendererStats {
  double uploadMs = 0.0;  // bricking, staging and upload, warm-up excluded
  double warmUpMs = 0.0;  // pipeline creation and the compile-triggering dispatch
  std::size_t bricksTotal = 0;
  std::size_t bricksResident = 0;
  vk::DeviceSize deviceBytes = 0;
  std::size_t splatsDrawn = 0;  // per frame
  std::size_t linesDrawn = 0;   // segments per frame
};

struct RendererOptions {
  // Frames this renderer will draw: 1 for a one-shot render, 0 when unknown (PlanInputs).
  int expectedFrames = 0;
};

class Renderer {
 public:
  // `scene` must have its defaults resolved; `volume` must outlive the renderer.
  Renderer(gpu::Context& context, const Scene& scene, const Volume& volume, RendererOptions options = {});

  Frame render(const CameraSettings& camera);
  Frame render() { return render(scene_.camera); }

  // Classification changes (an interactive viewer's edits): re-plans empty space, uploads
  // the bricks that became visible, refreshes the tables. The pipeline stays, unless the
  // exact transfer function's variant changes (its ramp capacities or step exponent, or
  // a switch to or from the table): then it is rebuilt (compiled at its warm-up).
  // A change that is not possible (transfer_evaluation "exact" with a step that is not a
  // power of two) throws and leaves the renderer as it was.
  void setTransferFunction(const TransferFunction& function);
  void setWindow(glm::dvec2 window);
  // A new step re-bakes the step-dependent tables (and pre-classified bricks); the bricks
  // keep the layout planned for the scene's step.
  void setStep(double step);
  void setJitterSeed(uint32_t seed) { scene_.jitterSeed = seed; }
  // A new threshold (nullopt: off) switches the pipeline where termination is switched on
  // or off; the tables and bricks stay.
  void setEarlyTermination(std::optional<double> threshold);
  // New table resolutions (lut_size, preintegration_size) re-bake the tables and replace
  // the device tables whose size changed; the bricks stay.
  void setTableSizes(int lutSize, int preintegrationSize);
  // A new splats.budget (none: every splat): the subset changes, nothing else. A renderer
  // built without a budget takes only one its splats fit (its pipeline has no subset stage).
  void setSplatBudget(std::optional<int> budget);
  // A transition's frame t = k / 2^24, k in [0, 2^24] (the scene's `animation`; throws
  // without one). Per frame only: the host decides the levels that moved, the splats draw
  // that range of their list and the raycaster keeps the rest; nothing is rebuilt.
  void setAnimationStep(uint32_t k);

  // The scene as given, with the edits made since.
  const Scene& scene() const { return scene_; }
  // The scene with the plan's choices for "auto" settings (the report's `settings`).
  Scene settings() const { return plannedSettings(scene_, plan_); }
  const ScenePlan& plan() const { return plan_; }
  // The transition as built (scenes with `animation`; null without one): its settings say
  // where levels depart and arrive, which the viewer's border jumps read.
  const TransitionModel* transition() const { return transition_.get(); }
  const RendererStats& stats() const { return stats_; }
  const RaycastVariant& variant() const { return raycast_ ? raycast_->variant() : plan_.variant; }

 private:
  // The occupancy of the plan's bricks for the current tables, boxes tightened to dual cells.
  BrickPlan planOccupancy() const;
  // Where rays can take samples, for planning the tiles that run.
  std::vector<IndexBox> contributingBoxes(const BrickPlan& occupancy) const;
  void reclassify();
  // Makes `variant` the current raycast pass: a spare one of that variant if there is one
  // (a rebuilt pipeline compiles again), else a new one.
  void useRaycastPass(const RaycastVariant& variant);
  void updateStats();

  gpu::Context& context_;
  Scene scene_;
  const Volume& volume_;
  gpu::CommandSubmitter submitter_;
  ClassificationTables tables_;
  CellRanges cells_;
  ScenePlan plan_;
  RendererStats stats_;
  std::unique_ptr<TransitionModel> transition_;  // scenes with `animation`
  std::unique_ptr<MaskImage> highlight_;         // a transition's neighbourhood (trajectories.highlight)
  std::unique_ptr<MaskImage> selection_;         // animation.select's sphere and box
  std::unique_ptr<SceneResources> resources_;
  std::vector<IndexBox> contributingBoxes_;  // where rays can take samples (screen_tiles.hpp)
  FrameTargets targets_;
  ClearPass clear_;
  std::unique_ptr<GeometryPasses> geometry_;  // scenes with splats or lines
  std::unique_ptr<RaycastPass> raycast_;      // scenes the raycaster draws (render_mode not "splats")
  // Passes of variants used before (the error estimate switches to others and back),
  // most recent last.
  std::vector<std::unique_ptr<RaycastPass>> sparePasses_;
  ReadbackPass readback_;
  ImageHazards hazards_;
  gpu::GpuTimer timer_;
};

}  // namespace voltra::render
