// The renderer of one scene: builds what the scene needs (device volume with the atlas
// encodings its variant reads, transfer table, raycast pipeline), then renders frames.
// A frame is: clear targets -> raycast (timed, over the tiles whose rays can meet the
// volume) -> copy to host. Later passes (splats,
// lines) compose after the raycast, reading its termination depth.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "gpu/sampler.hpp"
#include "gpu/timestamps.hpp"
#include "render/device_volume.hpp"
#include "render/raycast_pass.hpp"
#include "render/transfer_table.hpp"
#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"
#include "volume/preintegration.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;     // premultiplied, over the background
  std::vector<float> rayInfo;  // per pixel: termination depth, samples taken, 0, 0
  double gpuMs = 0.0;
  uint64_t samples = 0;
  std::size_t tilesRun = 0;    // workgroups dispatched (tiles whose rays can meet the volume)
  std::size_t tilesTotal = 0;  // tiles of the image
};

struct RendererStats {
  double uploadMs = 0.0;       // bricking, staging and upload, warm-up excluded
  double warmUpMs = 0.0;       // pipeline creation and the compile-triggering dispatch
  std::size_t bricksTotal = 0;
  std::size_t bricksResident = 0;
  vk::DeviceSize deviceBytes = 0;
  std::vector<AtlasEncoding> encodings;
};

class Renderer {
 public:
  // `scene` must have its defaults resolved; `volume` must outlive the renderer. An
  // "auto" brick size and value atlas are chosen here (scene() then holds the choices).
  Renderer(gpu::Context& context, const Scene& scene, const Volume& volume);

  Frame render(const CameraSettings& camera);
  Frame render() { return render(scene_.camera); }

  // Classification changes (an interactive viewer's edits): re-plans empty space, uploads
  // the bricks that became visible, refreshes the table. The pipeline stays, unless the
  // exact transfer function's variant changes (its ramp capacities or step exponent, or
  // a switch to or from the table): then it is rebuilt (compiled at its warm-up).
  // A change that is not possible (transfer_evaluation "exact" with a step that is not a
  // power of two) throws and leaves the renderer as it was.
  void setTransferFunction(const TransferFunction& function);
  void setWindow(glm::dvec2 window);
  // A new step re-bakes the step-dependent tables (and pre-classified bricks); the bricks
  // keep the size chosen for the scene's step.
  void setStep(double step);
  void setJitterSeed(uint32_t seed) { scene_.jitterSeed = seed; }
  const Scene& scene() const { return scene_; }
  const RendererStats& stats() const { return stats_; }
  const RaycastVariant& variant() const { return raycast_->variant(); }

 private:
  SkipCriteria skipCriteria() const;
  // The bricks' plan for the current tables, occupancy boxes tightened to dual cells.
  BrickPlan makePlan(bool skipping) const;
  BrickPlan refineBoxes(BrickPlan plan) const;
  void reclassify();
  void bakeTables();
  void planTiles(const BrickPlan& plan, const RaycastVariant& variant);
  // Makes `variant` the current pass: a spare one of that variant if there is one (a
  // rebuilt pipeline compiles again), else a new one.
  void useRaycastPass(const RaycastVariant& variant);
  const TransferRamps* ramps() const { return ramps_ ? &*ramps_ : nullptr; }
  // The scene's variant with the renderer's own choices (the atlas).
  RaycastVariant currentVariant() const;
  // Why a corner atlas cannot serve this scene (empty: it can), and whether to use one
  // (once bricks_ is laid out: the budget counts its slots).
  std::string cornerAtlasObstacle(const RaycastVariant& variant) const;
  bool chooseCornerAtlas(const RaycastVariant& variant) const;
  int autoBrickSize(const RaycastVariant& variant, int apron, std::optional<BrickPlan>& plan) const;
  // Why one atlas slot cannot hold the whole volume for this scene (empty: it can), and
  // whether to use one, given the texels of the resident bricks' own slots.
  std::string wholeVolumeObstacle(const RaycastVariant& variant, int apron) const;
  bool chooseWholeVolumeSlot(const RaycastVariant& variant, int apron, double residentTexels) const;
  // Bytes per texel of the atlases a voxel (not corner) value atlas needs.
  double voxelAtlasTexelBytes(const RaycastVariant& variant) const;

  gpu::Context& context_;
  Scene scene_;
  const Volume& volume_;
  gpu::CommandSubmitter submitter_;
  BrickLayout bricks_;
  CellRanges cells_;
  // The table; when the shader evaluates the transfer function exactly (ramps_), only
  // skipping reads it, its opacities raised to bound the exact function's.
  TransferLut lut_;
  std::optional<TransferRamps> ramps_;
  std::optional<PreintegrationTable> preintegration_;
  WindowMap window_;
  RendererStats stats_;
  std::unique_ptr<DeviceVolume> deviceVolume_;
  std::unique_ptr<TransferTable> transferTable_;
  std::unique_ptr<TransferTable> preintegrationTable_;
  std::optional<gpu::Sampler> volumeSampler_;  // its addressing depends on the atlas format
  gpu::Sampler linearSampler_;
  gpu::Image color_;
  gpu::Image rayInfo_;
  gpu::Buffer colorReadback_;
  gpu::Buffer rayInfoReadback_;
  gpu::GpuTimer timer_;
  std::unique_ptr<RaycastPass> raycast_;
  // Passes of variants used before (the error estimate's half step switches to and back),
  // most recent last; at most kSparePasses.
  std::vector<std::unique_ptr<RaycastPass>> sparePasses_;
  std::vector<IndexBox> contributingBoxes_;  // where rays can take samples (screen_tiles.hpp)
};

}  // namespace voltra::render
