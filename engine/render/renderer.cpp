#include "render/renderer.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "plan/splat_set.hpp"
#include "render/raycast_params.hpp"
#include "scene/ray_geometry.hpp"

namespace voltra::render {
namespace {

constexpr std::size_t kSparePasses = 3;
// Timestamp intervals: one per pass of the longest frame (clear, splats, lines, resolve,
// raycast, composite, read-back) and a margin.
constexpr uint32_t kTimedPasses = 8;

// Windowed value v in [0, 1] -> texture coordinate of entry v (size - 1) of a table.
glm::dvec2 tableCoordinates(int size) { return {double(size - 1) / size, 0.5 / size}; }

PlanLimits planLimits(const gpu::Context& context) {
  return {.maxImageDimension3D = context.limits().maxImageDimension3D,
          .maxMemoryAllocationSize = context.limits().maxMemoryAllocationSize};
}

}  // namespace

Renderer::Renderer(gpu::Context& context, const Scene& scene, const Volume& volume, RendererOptions options)
    : context_(context),
      scene_(scene),
      volume_(volume),
      submitter_(context),
      targets_(context, {scene.image.width, scene.image.height}),
      clear_(targets_),
      readback_(context, targets_),
      timer_(context, kTimedPasses) {
  Stopwatch upload;
  tables_ = bakeClassificationTables(scene_, volume_);
  cells_ = computeCellRanges(volume_, kCellSize, cellMargin(scene_));
  plan_ = planScene({.scene = scene_,
                     .volume = volume_,
                     .tables = tables_,
                     .cells = cells_,
                     .limits = planLimits(context_),
                     .expectedFrames = options.expectedFrames});
  if (scene_.animation) {
    Stopwatch time;
    transition_ = std::make_unique<TransitionModel>(buildTransition(scene_, volume_, tables_));
    log::info("transition: ", transition_->splats.splats.size(), " voxels animated over ", transition_->settings.levels,
              " levels in ", time.elapsedMs(), " ms");
    // Empty (one zero texel) without trajectories.highlight: the splats' shader binds it.
    highlight_ = std::make_unique<MaskImage>(context_, submitter_, transition_->highlight, "trajectories.highlight");
    if (transition_->positional)
      selection_ = std::make_unique<MaskImage>(context_, submitter_, transition_->selection, "animation.select");
  }
  if (scene_.hasGeometry()) {
    geometry_ =
        std::make_unique<GeometryPasses>(context_, submitter_, scene_, volume_, targets_, tables_,
                                         buildSplatSet(scene_, volume_, tables_), transition_.get(), highlight_.get());
  }
  if (scene_.hasRaycast()) {
    const BrickPlan occupancy = planOccupancy();
    resources_ = std::make_unique<SceneResources>(context_, submitter_, volume_, plan_, tables_, scene_.interpolation,
                                                  occupancy);
    stats_.uploadMs = upload.elapsedMs();
    useRaycastPass(plan_.variant);
    contributingBoxes_ = contributingBoxes(occupancy);
  } else {
    stats_.uploadMs = upload.elapsedMs();
  }
  updateStats();
  log::info("bricks: ", stats_.bricksResident, " of ", stats_.bricksTotal, " resident; device memory ",
            stats_.deviceBytes >> 20, " MiB; upload ", stats_.uploadMs, " ms; pipeline warm-up ", stats_.warmUpMs,
            " ms");
}

BrickPlan Renderer::planOccupancy() const {
  const SkipCriteria criteria = skipCriteria(scene_, tables_);
  BrickPlan occupancy = planBricks(plan_.bricks, cells_, criteria, plan_.variant.skipping);
  Stopwatch time;
  tightenOccupancyBoxes(volume_, plan_.bricks, cells_, criteria, occupancy);
  log::debug("occupancy boxes tightened to dual cells in ", time.elapsedMs(), " ms");
  return occupancy;
}

// Where a ray that crosses no resident brick ends exactly like one that misses the volume
// (no samples, no colour, infinite depth), tiles are planned by resident bricks; average,
// additive and isosurface rays produce a result from skipped bricks too (a mean, the
// table's colour at 0, a crossing at a brick face), so they use the volume's box.
std::vector<IndexBox> Renderer::contributingBoxes(const BrickPlan& occupancy) const {
  const RaycastVariant& variant = raycast_->variant();
  if (tilesByBricks(variant))
    return residentBrickBoxes(plan_.bricks, occupancy, variant.mode == shader::kModeComposite);
  return {IndexBox{glm::dvec3(0.0), glm::dvec3(volume_.dims())}};
}

void Renderer::useRaycastPass(const RaycastVariant& variant) {
  if (raycast_ && raycast_->variant() == variant) {
    raycast_->bindResources();
    return;
  }
  if (raycast_) sparePasses_.push_back(std::move(raycast_));
  const auto spare = std::find_if(sparePasses_.begin(), sparePasses_.end(),
                                  [&](const auto& pass) { return pass->variant() == variant; });
  if (spare != sparePasses_.end()) {
    raycast_ = std::move(*spare);
    sparePasses_.erase(spare);
    raycast_->bindResources();
    return;
  }
  if (sparePasses_.size() > kSparePasses) sparePasses_.erase(sparePasses_.begin());
  Stopwatch warmUp;
  raycast_ = std::make_unique<RaycastPass>(context_, variant, *resources_, targets_,
                                           geometry_ ? geometry_->insertedLayer() : nullptr, highlight_.get(),
                                           selection_.get());
  raycast_->warmUp(submitter_);
  hazards_.forget();  // the warm-up used the targets outside a frame
  stats_.warmUpMs = warmUp.elapsedMs();
}

void Renderer::setTransferFunction(const TransferFunction& function) {
  Scene next = scene_;
  next.transferFunction = function;
  exactTransfer(next);  // throws, before anything changes, where "exact" is not possible
  scene_.transferFunction = function;
  tables_ = bakeClassificationTables(scene_, volume_);
  reclassify();
}

void Renderer::setStep(double step) {
  validateStep(step, volume_);
  Scene next = scene_;
  next.step = step;
  exactTransfer(next);
  const int margin = cellMargin(scene_);
  scene_.step = step;
  tables_ = bakeClassificationTables(scene_, volume_);
  if (cellMargin(scene_) != margin) cells_ = computeCellRanges(volume_, kCellSize, cellMargin(scene_));
  reclassify();
}

void Renderer::setEarlyTermination(std::optional<double> threshold) {
  if (threshold && !(*threshold > 0.0 && *threshold <= 1.0))
    fail("early_termination ", *threshold, " must be in (0, 1], or off");
  scene_.earlyTermination = threshold;
  scene_.earlyTerminationAuto = false;
  if (resources_) useRaycastPass(plannedVariant(scene_, tables_.rampsOrNull(), plan_));
}

void Renderer::setSplatBudget(std::optional<int> budget) {
  if (budget && *budget < 1) fail("splats.budget ", *budget, " must be >= 1");
  if (geometry_) geometry_->setSplatBudget(budget);
  scene_.splats.budget = budget;
}

void Renderer::setTableSizes(int lutSize, int preintegrationSize) {
  if (lutSize < 2 || lutSize > kMaxLutSize) fail("lut_size ", lutSize, " must be in [2, ", kMaxLutSize, "]");
  if (preintegrationSize < kMinPreintegrationSize || preintegrationSize > kMaxPreintegrationSize) {
    fail("preintegration_size ", preintegrationSize, " must be in [", kMinPreintegrationSize, ", ",
         kMaxPreintegrationSize, "]");
  }
  scene_.lutSize = lutSize;
  scene_.preintegrationSize = preintegrationSize;
  tables_ = bakeClassificationTables(scene_, volume_);
  reclassify();
}

void Renderer::setWindow(glm::dvec2 window) {
  scene_.window = window;
  tables_.window = makeWindowMap(volume_, window.x, window.y);
  reclassify();
}

void Renderer::setAnimationStep(uint32_t k) {
  if (!scene_.animation) fail("the scene has no animation: there is no transition step to set");
  if (k > kTransitionSteps) fail("animation step ", k, " lies beyond 2^24 (t = k / 2^24 in [0, 1])");
  scene_.animation->k = k;
}

void Renderer::reclassify() {
  Stopwatch time;
  if (transition_) {
    *transition_ = buildTransition(scene_, volume_, tables_);
    if (highlight_) highlight_->update(transition_->highlight);
    if (selection_) selection_->update(transition_->selection);
  }
  if (geometry_)
    geometry_->reclassify(scene_, volume_, tables_, buildSplatSet(scene_, volume_, tables_), transition_.get());
  if (resources_) {
    const BrickPlan occupancy = planOccupancy();
    resources_->update(tables_, occupancy, plan_.variant.classification == shader::kClassificationPre);
    useRaycastPass(plannedVariant(scene_, tables_.rampsOrNull(), plan_));
    contributingBoxes_ = contributingBoxes(occupancy);
  }
  updateStats();
  log::info("reclassified in ", time.elapsedMs(), " ms: ", stats_.bricksResident, " of ", stats_.bricksTotal,
            " bricks resident");
}

void Renderer::updateStats() {
  stats_.bricksTotal = plan_.bricks.brickCount();
  stats_.bricksResident = resources_ ? resources_->volume().residentCount() : 0;
  stats_.deviceBytes = resources_ ? resources_->volume().deviceBytes() : 0;
  stats_.splatsDrawn = geometry_ ? geometry_->splatsDrawn() : 0;
  stats_.linesDrawn = geometry_ ? geometry_->linesDrawn() : 0;
}

Frame Renderer::render(const CameraSettings& camera) {
  const RayGeometry geometry = makeRayGeometry(scene_, volume_, camera);
  std::vector<const FramePass*> passes = {&clear_};
  TileSet tiles = allTiles(targets_.size(), scene_.tile);
  CropBox crop = raycastCrop(scene_, volume_.dims());
  RaycastKeep keep;
  bool raysSeeNothing = false;  // a transition whose animated voxels have all left the grid
  if (transition_) {
    const TransitionFrame moved = transitionFrame(*transition_, volume_.dims(), scene_.animation->k);
    crop = moved.crop;
    keep = moved.keep;
    raysSeeNothing = transition_->active && moved.state.raycastFirstLevel == moved.state.raycastEndLevel &&
                     moved.keep.selected == RaycastKeep{}.selected && !moved.keep.positional;
    if (geometry_) geometry_->setTransitionFrame(moved);
    stats_.splatsDrawn = geometry_ ? geometry_->splatsDrawn() : 0;
  }
  if (raycast_) {
    tiles = visibleTiles(geometry, targets_.size(), raycast_->variant().tile, contributingBoxes_);
    // No ray would take a visible sample: the composite puts the splats over the background.
    if (raysSeeNothing) tiles.tiles.clear();
    raycast_->setFrame(makeRaycastParams({.scene = &scene_,
                                          .geometry = &geometry,
                                          .bricks = &resources_->volume().brickLayout(),
                                          .atlas = &resources_->volume().atlasLayout(),
                                          .window = tables_.window,
                                          .gradientDecode = gradientDecode(plan_.encodings.back()),
                                          .lutCoordinates = tableCoordinates(tables_.lut.size),
                                          .preintegrationCoordinates = tableCoordinates(
                                              tables_.preintegration ? tables_.preintegration->size : 1),
                                          .ramps = tables_.rampsOrNull(),
                                          .crop = crop,
                                          .keep = keep,
                                          .highlight = raycast_->variant().highlight ? highlight_.get() : nullptr,
                                          .selection = raycast_->variant().selectionMask ? selection_.get() : nullptr}),
                       tiles);
  }
  // Without a raycast every pixel is the clear's, and the layer's composite covers them.
  clear_.setFrame(scene_.image.background, raycast_ && tiles.complete());
  if (geometry_) {
    geometry_->setFrame(scene_, volume_, geometry.frame, raycast_ ? &tiles : nullptr);
    const auto before = geometry_->beforeRaycast();
    passes.insert(passes.end(), before.begin(), before.end());
  }
  if (raycast_) passes.push_back(raycast_.get());
  if (geometry_) {
    const auto after = geometry_->afterRaycast();
    passes.insert(passes.end(), after.begin(), after.end());
  }
  passes.push_back(&readback_);
  if (passes.size() > kTimedPasses) fail("a frame of ", passes.size(), " passes; the timer holds ", kTimedPasses);

  timer_.reset();
  submitter_.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    for (uint32_t i = 0; i < passes.size(); ++i) {
      hazards_.order(cmd, passes[i]->uses());
      timer_.begin(cmd, i);
      passes[i]->record(cmd);
      timer_.end(cmd, i);
    }
  });

  Frame frame;
  readback_.read(frame);
  for (uint32_t i = 0; i < passes.size(); ++i) {
    frame.passes.push_back({std::string(passes[i]->name()), timer_.milliseconds(i)});
    if (passes[i] != &readback_) frame.gpuMs += frame.passes.back().ms;
  }
  frame.tilesRun = raycast_ ? tiles.tiles.size() : 0;
  frame.tilesTotal = tiles.total();
  frame.splatsDrawn = stats_.splatsDrawn;
  frame.splatsReused = geometry_ ? geometry_->splatsReused() : 0;
  frame.splatStacks = geometry_ ? geometry_->splatStacks() : 0;
  frame.linesDrawn = stats_.linesDrawn;
  double samples = 0.0;
  for (std::size_t i = 1; i < frame.rayInfo.size(); i += 4) samples += frame.rayInfo[i];
  frame.samples = uint64_t(samples);
  return frame;
}

}  // namespace voltra::render
