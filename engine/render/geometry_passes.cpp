#include "render/geometry_passes.hpp"

#include "render/geometry_params.hpp"

namespace voltra::render {

GeometryPasses::GeometryPasses(gpu::Context& context, gpu::CommandSubmitter& submitter, const Scene& scene,
                               const Volume& volume, const FrameTargets& frame, const ClassificationTables& tables,
                               const SplatSet& splats, const TransitionModel* transition, const MaskImage* highlight)
    : context_(context),
      raycast_(scene.hasRaycast()),
      inRay_(scene.compositing == GeometryCompositing::kInRay || !scene.hasRaycast()),
      transition_(transition),
      highlight_(highlight),
      tableSampler_(context, vk::Filter::eLinear, "splat table sampler") {
  const bool oit = scene.hasSplats() && scene.splats.blend == SplatBlend::kWeightedOit;
  const GeometryOutput output = !inRay_ ? GeometryOutput::kOver : (oit ? GeometryOutput::kOit : GeometryOutput::kLayer);
  if (output != GeometryOutput::kOver) layer_ = std::make_unique<GeometryLayer>(context, frame.size(), oit);
  const auto target = [&](bool first) {
    return GeometryTarget{.output = output, .layer = layer_.get(), .frame = &frame, .clearsLayer = first};
  };
  if (scene.hasSplats()) {
    splatLut_ = &tables.splatLut;
    splatTable_ = std::make_unique<TransferTable>(context, submitter, tables.splatLut);
    splats_ = std::make_unique<SplatPass>(context, submitter, scene, *splatTable_, tableSampler_, target(true),
                                          transition ? transition->degree : 0, highlight);
    if (transition) {
      splats_->setSplats(transition->splats, transition->records, transition->settings.levels, transition->stacks);
    } else {
      splats_->setSplats(splats);
    }
  }
  // With trajectories asked for, even where this classification leaves the neighbourhood
  // empty: a later one may not.
  if (scene.hasLines() || (transition && scene.animation->trajectories))
    lines_ = std::make_unique<LinePass>(context, submitter, scene, volume, target(!scene.hasSplats()), transition);
  if (raycast_ && inRay_ && oit) {
    resolve_ = std::make_unique<LayerCompositePass>(context, *layer_, frame, true, LayerTarget::kLayer, scene.tile);
    resolve_->warmUp(submitter);
  }
  if (inRay_) {
    composite_ = std::make_unique<LayerCompositePass>(context, *layer_, frame, oit && !raycast_,
                                                      LayerTarget::kOverBackground, scene.tile);
    composite_->warmUp(submitter);
  }
}

const GeometryLayer* GeometryPasses::insertedLayer() const { return raycast_ && inRay_ ? layer_.get() : nullptr; }

std::vector<const FramePass*> GeometryPasses::beforeRaycast() const {
  std::vector<const FramePass*> passes;
  if (!inRay_) return passes;
  if (splats_) passes.push_back(splats_.get());
  if (lines_) passes.push_back(lines_.get());
  if (resolve_) passes.push_back(resolve_.get());
  return passes;
}

std::vector<const FramePass*> GeometryPasses::afterRaycast() const {
  std::vector<const FramePass*> passes;
  if (inRay_) {
    if (composite_) passes.push_back(composite_.get());
    return passes;
  }
  if (splats_) passes.push_back(splats_.get());
  if (lines_) passes.push_back(lines_.get());
  return passes;
}

void GeometryPasses::setFrame(const Scene& scene, const Volume& volume, const ViewFrame& frame,
                              const TileSet* raycastTiles) {
  static const TransferLut kNoTable;
  const shader::GeometryParams params =
      makeGeometryParams(scene, volume, frame, splatLut_ ? *splatLut_ : kNoTable, pointLimits(context_));
  if (splats_ && transition_) {
    shader::GeometryParams moving = params;
    moving.liftWorld = glm::vec3(transition_->liftWorld);
    moving.volumeCentre = glm::vec3(transition_->volumeCentre);
    moving.outward = float(transition_->outward);
    moving.reverse = transition_->reverseCurve ? 1u : 0u;
    if (const NeighbourhoodHighlight* tint = scene.neighbourhoodHighlight(); tint && highlight_) {
      moving.highlightOrigin = highlight_->origin();
      moving.highlightExtent = highlight_->extent();
      moving.highlightColor = glm::vec3(tint->color);
      moving.highlightStrength = float(tint->strength);
    }
    splats_->setFrame(moving);
  } else if (splats_) {
    splats_->setFrame(params);
  }
  if (lines_) lines_->setFrame(params);
  const glm::ivec2 size(scene.image.width, scene.image.height);
  if (resolve_) resolve_->setFrame(allTiles(size, scene.tile), scene.image.background);
  if (composite_) {
    composite_->setFrame(raycastTiles ? missingTiles(*raycastTiles) : allTiles(size, scene.tile),
                         scene.image.background);
  }
}

void GeometryPasses::setTransitionFrame(const TransitionFrame& frame) {
  if (splats_)
    splats_->setTransitionFrame(frame.state.splats, frame.state.splatsAtDestination, frame.positionParameters,
                                frame.stacks);
}

void GeometryPasses::setSplatBudget(std::optional<int> budget) {
  if (splats_) splats_->setBudget(budget);
}

void GeometryPasses::reclassify(const Scene& scene, const Volume& volume, const ClassificationTables& tables,
                                const SplatSet& splats, const TransitionModel* transition) {
  if (lines_) lines_->reclassify(scene, volume, transition);
  if (!splats_) return;
  splatLut_ = &tables.splatLut;
  splatTable_->update(tables.splatLut);
  transition_ = transition;
  if (transition) {
    splats_->setSplats(transition->splats, transition->records, transition->settings.levels, transition->stacks);
  } else {
    splats_->setSplats(splats);
  }
}

}  // namespace voltra::render
