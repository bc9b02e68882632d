// The graphics side of a scene's frame: the splat and line passes, the geometry layer they
// draw into, and the layer's compute passes, arranged for the scene's compositing:
//   in_ray:  splats -> lines -> [OIT resolve] -> raycast (inserts the layer) -> composite
//            (the layer over the background in the tiles no ray ran for)
//   over:    raycast -> splats -> lines (over the colour, tested against the ray depth)
//   render_mode splats: splats -> lines -> composite (over the background, every tile)
// Built only for scenes with splats or lines.
#pragma once

#include <memory>
#include <vector>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/sampler.hpp"
#include "plan/classification_tables.hpp"
#include "plan/splat_set.hpp"
#include "plan/transition_plan.hpp"
#include "render/frame_pass.hpp"
#include "render/frame_targets.hpp"
#include "render/geometry_layer.hpp"
#include "render/layer_composite_pass.hpp"
#include "render/line_pass.hpp"
#include "render/screen_tiles.hpp"
#include "render/splat_pass.hpp"
#include "render/transfer_table.hpp"
#include "scene/scene.hpp"
#include "scene/view_frame.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

class GeometryPasses {
 public:
  // `transition`: the scene's transition (its splat list replaces `splats`), or null.
  GeometryPasses(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene, const Volume& volume,
                 const FrameTargets& frame, const ClassificationTables& tables, const SplatSet& splats,
                 const TransitionModel* transition = nullptr, const MaskImage* highlight = nullptr);

  // The layer the raycaster inserts into its march (compositing "in_ray"), else null.
  const GeometryLayer* insertedLayer() const;
  std::vector<const FramePass*> beforeRaycast() const;
  std::vector<const FramePass*> afterRaycast() const;

  // The frame's camera; `raycastTiles` the tiles the raycaster runs (null: no raycast).
  void setFrame(const Scene& scene, const Volume& volume, const ViewFrame& frame, const TileSet* raycastTiles);
  // A transition's frame: the splats in motion or arrived, each level's t_a.
  void setTransitionFrame(const TransitionFrame& frame);
  // A new classification: the splats and their table, lines coloured by value.
  void reclassify(const Scene& scene, const Volume& volume, const ClassificationTables& tables, const SplatSet& splats,
                  const TransitionModel* transition = nullptr);

  // A new splats.budget (SplatPass::setBudget).
  void setSplatBudget(std::optional<int> budget);

  std::size_t splatsDrawn() const { return splats_ ? splats_->splatCount() : 0; }
  std::size_t splatsReused() const { return splats_ ? splats_->splatsReused() : 0; }
  std::size_t splatStacks() const { return splats_ ? splats_->stacksDrawn() : 0; }
  std::size_t linesDrawn() const { return lines_ ? lines_->segmentCount() : 0; }

 private:
  gpu::Context& context_;
  bool raycast_;
  bool inRay_;
  const TransferLut* splatLut_ = nullptr;
  const TransitionModel* transition_ = nullptr;
  const MaskImage* highlight_ = nullptr;  // a transition's neighbourhood (read with trajectories.highlight)
  gpu::Sampler tableSampler_;
  std::unique_ptr<TransferTable> splatTable_;
  std::unique_ptr<GeometryLayer> layer_;
  std::unique_ptr<SplatPass> splats_;
  std::unique_ptr<LinePass> lines_;
  std::unique_ptr<LayerCompositePass> resolve_;    // in_ray with OIT: before the raycast
  std::unique_ptr<LayerCompositePass> composite_;  // the layer over the background (or none)
};

}  // namespace voltra::render
