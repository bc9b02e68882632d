#include "view/render_levels.hpp"

#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "view/refinement_policy.hpp"

namespace voltra::view {
namespace {

bool samePoints(const TransferFunction& a, const TransferFunction& b) {
  if (a.points().size() != b.points().size()) return false;
  for (std::size_t i = 0; i < a.points().size(); ++i) {
    if (a.points()[i].value != b.points()[i].value || a.points()[i].rgba != b.points()[i].rgba) return false;
  }
  return true;
}

}  // namespace

glm::ivec2 levelSize(glm::ivec2 full, int divisor) { return (full + divisor - 1) / divisor; }

RenderLevels::RenderLevels(gpu::Context& context, const Volume& volume, Scene scene, std::vector<int> divisors)
    : context_(context), volume_(volume), scene_(std::move(scene)) {
  for (int divisor : divisors) {
    if (divisor < 1) fail("render level divisor ", divisor);
    levels_.push_back({.divisor = divisor, .renderer = nullptr});
  }
}

glm::ivec2 RenderLevels::size(int level) const {
  return levelSize({scene_.image.width, scene_.image.height}, levels_[level].divisor);
}

bool RenderLevels::update(const Scene& next) {
  if (!sameExceptChangePaths(scene_, next)) {
    // The level drawn last is built at once, so that settings the renderer refuses throw
    // here and leave the renderers as they were.
    const Scene previous = scene_;
    scene_ = next;
    std::unique_ptr<render::Renderer> first;
    try {
      first = makeRenderer(lastLevel_);
    } catch (...) {
      scene_ = previous;
      throw;
    }
    for (Level& level : levels_) level.renderer.reset();
    levels_[lastLevel_].renderer = std::move(first);
    return true;
  }
  const Scene previous = scene_;
  scene_ = next;
  if (render::Renderer* last = levels_[lastLevel_].renderer.get()) {
    try {
      applyChangePaths(*last);
    } catch (...) {
      scene_ = previous;
      applyChangePaths(*last);  // what it held before: possible, it rendered with it
      throw;
    }
  }
  return false;
}

void RenderLevels::applyChangePaths(render::Renderer& renderer) const {
  const Scene& have = renderer.scene();
  if (have.window != scene_.window && scene_.window) renderer.setWindow(*scene_.window);
  if (!samePoints(have.transferFunction, scene_.transferFunction))
    renderer.setTransferFunction(scene_.transferFunction);
  if (have.step != scene_.step) renderer.setStep(scene_.step);
  if (have.earlyTermination != scene_.earlyTermination) renderer.setEarlyTermination(scene_.earlyTermination);
  if (scene_.animation && have.animation && have.animation->k != scene_.animation->k)
    renderer.setAnimationStep(scene_.animation->k);
}

render::ErrorEstimate RenderLevels::estimateError(const render::Frame& frame, const CameraSettings& camera) {
  Level& full = levels_.at(0);
  if (!full.renderer || frame.width != size(0).x || frame.height != size(0).y)
    fail("error estimate: the full-quality frame is not level 0's current one");
  applyChangePaths(*full.renderer);
  full.renderer->setJitterSeed(scene_.jitterSeed);
  return render::estimateError(*full.renderer, frame, camera, OutputPrecision::kEightBit);
}

const anim::TransitionSettings* RenderLevels::transitionSettings() const {
  for (const Level& level : levels_) {
    if (!level.renderer) continue;
    const TransitionModel* model = level.renderer->transition();
    return model && model->active ? &model->settings : nullptr;
  }
  return nullptr;
}

int RenderLevels::nextUnbuilt() const {
  for (int level = count() - 1; level >= 0; --level) {
    if (!levels_[level].renderer) return level;
  }
  return -1;
}

std::unique_ptr<render::Renderer> RenderLevels::makeRenderer(int level) const {
  Scene scaled = scene_;
  const glm::ivec2 pixels = size(level);
  scaled.image.width = pixels.x;
  scaled.image.height = pixels.y;
  if (scaled.hasSplats()) scaled.splats.budget = levelSplatBudget(scene_.splats.budget, pixels, levels_[level].divisor);
  return std::make_unique<render::Renderer>(context_, scaled, volume_);
}

double RenderLevels::build(int level) {
  Stopwatch watch;
  levels_.at(level).renderer = makeRenderer(level);
  return watch.elapsedMs();
}

render::Frame RenderLevels::render(int level, const CameraSettings& camera, uint32_t jitterSeed) {
  Level& chosen = levels_.at(level);
  lastBuildMs_ = 0.0;
  if (!chosen.renderer) {
    lastBuildMs_ = build(level);
  } else {
    applyChangePaths(*chosen.renderer);
  }
  lastLevel_ = level;
  chosen.renderer->setJitterSeed(jitterSeed);
  return chosen.renderer->render(camera);
}

}  // namespace voltra::view
