// The per-scene plan: how the volume is laid out on the device (brick size, atlas slots,
// what a value-atlas texel holds, the atlases' encodings) and the raycaster's variant, as
// pure functions of the scene, the volume, its classification and the device's limits.
// Decided once, before any GPU resource exists; the report's `settings` come from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/classification_tables.hpp"
#include "plan/raycast_variant.hpp"
#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/volume.hpp"

namespace voltra {

// The device limits the plan respects (read from gpu::Context by the renderer).
struct PlanLimits {
  uint32_t maxImageDimension3D = 0;
  uint64_t maxMemoryAllocationSize = 0;
};

struct PlanInputs {
  const Scene& scene;  // defaults resolved
  const Volume& volume;
  const ClassificationTables& tables;
  const CellRanges& cells;  // kCellSize, cellMargin(scene)
  PlanLimits limits;
  // Frames the renderer will draw: 1 for a one-shot render (an atlas whose upload costs
  // more than one frame saves is not worth it there), 0 when unknown (a series).
  int expectedFrames = 0;
};

struct ScenePlan {
  BrickLayout bricks;                           // brick size, apron, whole-volume slot
  ValueAtlas valueAtlas = ValueAtlas::kVoxels;  // voxels or corners, never auto
  // The atlases the variant reads: the sampled or loaded one first; pre-classified
  // shading adds the value(+gradient) atlas its gradients come from.
  std::vector<AtlasEncoding> encodings;
  // The sampler's addressing: clamp-to-border for R8 atlases (see scene_plan.cpp).
  bool clampToBorder = false;
  RaycastVariant variant;  // for the scene as planned
};

// Throws voltra::Error, naming the setting, where the scene cannot be rendered as asked
// (a step with more than 2^24 samples per ray, a forced layout that does not apply, ...).
ScenePlan planScene(const PlanInputs& inputs);

// The variant of `scene` (after an edit: a new step or transfer function) with the
// plan's atlas choices.
RaycastVariant plannedVariant(const Scene& scene, const TransferRamps* ramps, const ScenePlan& plan);

// The scene with the plan's choices in place of "auto": what the report's settings show,
// and what renders the same image when rendered again.
Scene plannedSettings(Scene scene, const ScenePlan& plan);

// Refusals that do not depend on the layout: checked by planScene, and on edits.
void validateScene(const Scene& scene, const Volume& volume);
void validateStep(double step, const Volume& volume);

// Where tiles are planned by the resident bricks (composite, MIP and MinIP rays that
// cross no resident brick end like rays that miss the volume) rather than by its box.
bool tilesByBricks(const RaycastVariant& variant);

}  // namespace voltra
