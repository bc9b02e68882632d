#include "view/viewer.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "io/image_writer.hpp"
#include "reference/pick.hpp"
#include "report.hpp"
#include "scene/output_precision.hpp"
#include "scene/scene_json.hpp"
#include "view/input_bindings.hpp"
#include "view/neighbourhood_edits.hpp"
#include "view/transfer_edits.hpp"
#include "view/transition_steps.hpp"
#include "view/ui_scale.hpp"

namespace voltra::view {
namespace {

// Bins of the histogram read once; the editor draws 180 of them over any window.
constexpr int kHistogramBins = 4096;
// A window being resized rebuilds the renderers once its size has held this long.
constexpr double kResizeSettleMs = 200.0;
// The classified opacity a picked voxel exceeds: a voxel the eye can see at all.
constexpr double kPickOpacity = 0.05;
// Seeds of the jittered frames after the first: the golden-ratio step, as error_estimate.cpp.
constexpr uint32_t kSeedStep = 0x9E3779B9u;

double medianOf(std::vector<double> values) { return app::median(std::move(values)); }

}  // namespace

Viewer::Viewer(gpu::Context& context, Window& window, const Volume& volume, Scene scene, ViewerOptions options)
    : context_(context),
      window_(window),
      volume_(volume),
      options_(std::move(options)),
      policy_{.budgetMs = options_.budgetMs},
      ui_(window,
          chooseUiScale(window.contentScale(), window.framebufferSize(), window.windowSize(), options_.uiScale)),
      presenter_(context, window),
      levels_(context, volume,
              [&] {
                const glm::ivec2 pixels = window.framebufferSize();
                if (pixels.x > 0 && pixels.y > 0) scene.image.width = pixels.x, scene.image.height = pixels.y;
                return scene;
              }()),
      bins_(binValues(volume, kHistogramBins)),
      start_(std::chrono::steady_clock::now()) {
  panels_.push_back(makeRenderingPanel());
  panels_.push_back(makeTransferPanel());
  panels_.push_back(makeStatusPanel());
  if (levels_.scene().animation) panels_.push_back(makeTransitionPanel());
  panels_.push_back(makeHistogramPanel(volume));
  pickDiameter_ = 0.1 * glm::length(volume.indexToWorld() * glm::dvec3(volume.dims()));
  home_ = levels_.scene().camera;
  camera_ = home_;
  edited_ = levels_.scene();
  lastFramebuffer_ = window.framebufferSize();
  for (int level = 0; level < levels_.count(); ++level) {
    const glm::ivec2 size = levels_.size(level);
    timings_.push_back({.pixels = double(size.x) * size.y, .ms = -1.0});
  }
}

Viewer::~Viewer() = default;

double Viewer::nowMs() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

void Viewer::run() {
  while (!window_.shouldClose()) frame();
  context_.device().waitIdle();
  if (options_.framesLog) writeFramesLog();
  if (!options_.script.empty()) {
    std::vector<double> interactive, loops;
    for (const auto& entry : log_) {
      if (entry["stage"] == "interactive") interactive.push_back(entry["render_ms"].get<double>());
      if (entry["stage"] == "interactive") loops.push_back(entry["frame_ms"].get<double>());
    }
    std::printf("frames %d; interactive %zu, median render %.1f ms, median frame %.1f ms (%.1f/s)", frameIndex_,
                interactive.size(), medianOf(interactive), medianOf(loops),
                loops.empty() ? 0.0 : 1000.0 / medianOf(loops));
    for (double ms : stillMs_) std::printf("; full quality %.0f ms after the last input", ms);
    std::printf("\n");
  }
}

void Viewer::frame() {
  const double loopStart = nowMs();
  const bool scripted = event_ < options_.script.size();
  window_.pollEvents(!scripted && lastStage_ == Stage::kIdle ? 0.05 : 0.0);
  const InputState input = window_.takeInput();

  ui_.newFrame();
  PanelContext panels{.settings = edited_,
                      .bins = bins_,
                      .status = status_,
                      .screenshotPath = screenshotPath_,
                      .scenePath = scenePath_,
                      .pickDiameter = pickDiameter_,
                      .transition = levels_.transitionSettings(),
                      .uiScale = ui_.scale()};
  for (const auto& panel : panels_) panel->draw(panels);
  // Ctrl-click on the volume (not on a panel) picks the trajectories' neighbourhood there.
  const bool pick =
      edited_.animation && !ui_.wantsMouse() && ImGui::GetIO().KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  const glm::dvec2 pickPixel =
      glm::dvec2(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y) *
      glm::dvec2(ImGui::GetIO().DisplayFramebufferScale.x, ImGui::GetIO().DisplayFramebufferScale.y);
  ImGui::Render();
  if (pick) {
    try {
      if (!pickNeighbourhood(pickPixel, pickDiameter_)) status_.message = "pick: no visible voxel under the cursor";
    } catch (const Error& error) {
      status_.message = error.what();
    }
  }

  bool changed = false;
  // The cursor moves in screen units: a drag of the window's height, in those, pans one view height.
  const InputEffect effect =
      applyInput(input, camera_, home_, std::max(1, window_.windowSize().y), !ui_.wantsMouse(), !ui_.wantsKeyboard());
  changed |= effect.cameraMoved;
  if (effect.quit) window_.requestClose();
  if (panels.requests.resetCamera) camera_ = home_, changed = true;
  if (panels.requests.view) camera_ = axisView(camera_, *panels.requests.view, *home_.up), changed = true;
  if (panels.requests.patientView) camera_ = patientView(camera_, *panels.requests.patientView), changed = true;
  if (panels.edited) pending_ = edited_;
  if (scripted) changed |= stepScript();
  changed |= applyPending();
  followWindowSize();
  if (changed) {
    lastInputMs_ = nowMs();
    fullCurrent_ = false;
    accumulated_ = 0;
    status_.estimate.clear();  // it was of another frame
  }
  try {
    if (panels.requests.screenshot) writeScreenshot(screenshotPath_);
    if (panels.requests.saveScene) saveScene(scenePath_);
    if (panels.requests.errorEstimate) estimateError();
  } catch (const Error& error) {
    status_.message = error.what();
  }
  renderStep();
  Stopwatch present;
  presenter_.present(shown_, ImGui::GetDrawData());
  log_.back()["present_ms"] = present.elapsedMs();

  const double end = nowMs();
  status_.loopMs = end - (frameIndex_ > 0 ? lastLoopMs_ : loopStart);
  lastLoopMs_ = end;
  log_.back()["frame_ms"] = status_.loopMs;
  ++frameIndex_;
  if (event_ >= options_.script.size() && !options_.script.empty()) window_.requestClose();
}

bool Viewer::applyPending() {
  if (!pending_) return false;
  // Edits a change path takes go at once; the others (a rebuild) when the widget is let go.
  if (!sameExceptChangePaths(levels_.scene(), *pending_) && ImGui::IsAnyItemActive()) return false;
  Scene next = std::move(*pending_);
  pending_.reset();
  const std::optional<ScriptEvent> event = std::move(pendingEvent_);
  pendingEvent_.reset();
  try {
    const bool rebuilt = levels_.update(next);
    rebuilds_ += rebuilt ? 1 : 0;
    if (rebuilt) {
      for (RenderLevelTiming& timing : timings_) timing.ms = -1.0;
    }
    status_.message.clear();
  } catch (const Error& error) {
    edited_ = levels_.scene();
    if (event) fail("script ", describe(*event), ": ", error.what());
    status_.message = error.what();
    return false;
  }
  return true;
}

void Viewer::followWindowSize() {
  const glm::ivec2 size = window_.framebufferSize();
  if (size != lastFramebuffer_) {
    lastFramebuffer_ = size;
    framebufferChangedMs_ = nowMs();
  }
  const Scene& scene = levels_.scene();
  if (size.x <= 0 || size.y <= 0 || (size.x == scene.image.width && size.y == scene.image.height)) return;
  if (nowMs() - framebufferChangedMs_ < kResizeSettleMs) return;
  Scene next = scene;
  next.image.width = size.x;
  next.image.height = size.y;
  levels_.update(next);
  edited_.image = next.image;
  for (int level = 0; level < levels_.count(); ++level) {
    const glm::ivec2 pixels = levels_.size(level);
    timings_[level] = {.pixels = double(pixels.x) * pixels.y, .ms = -1.0};
  }
  lastInputMs_ = nowMs();
  fullCurrent_ = false;
  accumulated_ = 0;
}

void Viewer::renderStep() {
  const Scene& scene = levels_.scene();
  const RefinementStep step = nextStep({.msSinceInput = nowMs() - lastInputMs_,
                                        .fullFrameCurrent = fullCurrent_,
                                        .accumulated = accumulated_,
                                        .jitter = scene.jitter,
                                        .levels = timings_},
                                       policy_);
  lastStage_ = step.stage;
  nlohmann::json entry = {{"frame", frameIndex_}, {"t_ms", nowMs()}, {"stage", stageName(step.stage)}};
  if (step.stage == Stage::kIdle) {
    // Idle time builds the levels not built yet, coarsest first, so that the first drag
    // does not wait for one.
    const int unbuilt = levels_.nextUnbuilt();
    entry["render_ms"] = 0.0;
    entry["build_ms"] = unbuilt >= 0 ? levels_.build(unbuilt) : 0.0;
    if (unbuilt >= 0) entry["level"] = unbuilt;
    log_.push_back(entry);
    status_.stage = Stage::kIdle;
    return;
  }
  const uint32_t seed =
      step.stage == Stage::kAccumulate ? scene.jitterSeed + kSeedStep * uint32_t(accumulated_) : scene.jitterSeed;
  Stopwatch watch;
  render::Frame frame = levels_.render(step.level, camera_, seed);
  const double buildMs = levels_.lastBuildMs();
  const double renderMs = watch.elapsedMs() - buildMs;
  timings_[step.level].ms = smoothedMs(timings_[step.level].ms, renderMs, policy_.smoothing);
  Stopwatch display;
  if (step.stage == Stage::kInteractive) {
    shown_ = toDisplayPixels(frame.width, frame.height, frame.rgba);
  } else if (step.stage == Stage::kFull) {
    mean_ = frame.rgba;
    accumulated_ = 1;
    fullCurrent_ = true;
    shown_ = toDisplayPixels(frame.width, frame.height, frame.rgba);
    if (lastInputMs_ >= 0.0) stillMs_.push_back(nowMs() - lastInputMs_);
  } else {
    accumulate(mean_, accumulated_, frame.rgba);
    ++accumulated_;
    shown_ = toDisplayPixels(frame.width, frame.height, mean_);
  }
  entry["display_ms"] = display.elapsedMs();  // the read-back's conversion to 8 bits (and the mean)
  status_.stage = step.stage;
  status_.size = {frame.width, frame.height};
  status_.fullSize = {scene.image.width, scene.image.height};
  status_.accumulated = step.stage == Stage::kInteractive ? 0 : accumulated_;
  status_.renderMs = renderMs;
  status_.passes = frame.passes;
  status_.samples = frame.samples;
  status_.splats = frame.splatsDrawn;
  status_.lines = frame.linesDrawn;
  if (buildMs > 0.0) status_.buildMs = buildMs;
  entry["level"] = step.level;
  entry["width"] = frame.width;
  entry["height"] = frame.height;
  entry["render_ms"] = renderMs;
  entry["build_ms"] = buildMs;
  entry["gpu_ms"] = frame.gpuMs;
  nlohmann::json passes = nlohmann::json::object();
  for (const render::PassTime& pass : frame.passes) passes[pass.name] = pass.ms;
  entry["passes_ms"] = passes;
  entry["samples"] = frame.samples;
  entry["splats_drawn"] = frame.splatsDrawn;
  entry["lines_drawn"] = frame.linesDrawn;  // trajectory segments: the neighbourhood on screen
  entry["accumulated"] = status_.accumulated;
  if (step.stage == Stage::kFull) fullFrame_ = std::move(frame);
  log_.push_back(entry);
}

void Viewer::ensureFullFrame() {
  if (fullCurrent_) return;
  const Scene& scene = levels_.scene();
  fullFrame_ = levels_.render(0, camera_, scene.jitterSeed);
  fullCurrent_ = true;
  mean_ = fullFrame_.rgba;
  accumulated_ = 1;
  shown_ = toDisplayPixels(fullFrame_.width, fullFrame_.height, fullFrame_.rgba);
}

void Viewer::writeScreenshot(const std::filesystem::path& path) {
  io::checkImagePath(path);
  ensureFullFrame();
  io::writeImage(path, fullFrame_.width, fullFrame_.height, fullFrame_.rgba);
  status_.message = "wrote " + path.string();
  log::info("screenshot ", path.string());
}

void Viewer::saveScene(const std::filesystem::path& path) {
  Scene scene = levels_.scene();
  scene.camera = camera_;
  // Absolute, so that the file renders from any folder.
  if (!scene.volume.file.empty()) scene.volume.file = std::filesystem::absolute(scene.volume.file);
  if (scene.lines.file) scene.lines.file = std::filesystem::absolute(*scene.lines.file);
  app::writeJson(path, sceneToJson(scene));
  status_.message = "wrote " + path.string();
}

void Viewer::estimateError() {
  const Scene& scene = levels_.scene();
  if (!scene.hasRaycast())
    fail("the error estimate is the raycaster's; render_mode \"", nameOf(scene.renderMode), "\" has no raycast");
  ensureFullFrame();
  const render::ErrorEstimate estimate = levels_.estimateError(fullFrame_, camera_);
  char text[160];
  std::snprintf(text, sizeof(text), "error estimate: RMSE %.2f/255, max %.1f/255 (%.0f ms):", estimate.rmse * 255.0,
                estimate.maxAbs * 255.0, estimate.extraMs);
  status_.estimate = text;
  nlohmann::json sources = nlohmann::json::object();
  for (const render::SourceEstimate& source : estimate.sources) {
    std::snprintf(text, sizeof(text), " %s %.2f", source.name.c_str(), source.size.rmse * 255.0);
    status_.estimate += text;
    sources[source.name] = source.size.rmse;
  }
  estimates_.push_back({{"frame", frameIndex_},
                        {"rmse", estimate.rmse},
                        {"max_abs", estimate.maxAbs},
                        {"extra_ms", estimate.extraMs},
                        {"rmse_by_source", sources}});
  log::info(status_.estimate);
}

Scene Viewer::withSettings(const nlohmann::json& keys) const {
  Scene current = levels_.scene();
  current.camera = camera_;
  nlohmann::json document = sceneToJson(current);
  for (const auto& [key, value] : keys.items()) {
    if (key == "volume" || key.starts_with("volume.") || key == "image" || key.starts_with("image."))
      fail("set: '", key,
           "' cannot change in the viewer (the volume is loaded; the window's size is the image's: use resize)");
    applyOverride(document, key + "=" + value.dump());
  }
  Scene next = parseScene(document, ".");
  if (next.histogramImage())
    fail("set: render_mode \"", nameOf(next.renderMode),
         "\" is a chart of the histogram; the viewer shows a rendering");
  resolveDefaults(next, volume_);
  resolveEarlyTermination(next, OutputPrecision::kEightBit);
  return next;
}

bool Viewer::pickNeighbourhood(glm::dvec2 pixel, double diameter) {
  const std::optional<reference::PickedVoxel> hit =
      reference::pickVoxel(levels_.scene(), volume_, camera_, pixel, kPickOpacity);
  if (!hit) return false;
  selectSphere(edited_, hit->centre, diameter);
  pending_ = edited_;
  status_.message = concat("picked voxel (", hit->voxel.x, ", ", hit->voxel.y, ", ", hit->voxel.z, ")");
  return true;
}

bool Viewer::stepScript() {
  const ScriptEvent& e = options_.script[event_];
  bool changed = false;
  bool done = true;
  try {
    switch (e.kind) {
      case ScriptEvent::Kind::kOrbit:
        camera_ = orbit(camera_, e.amount.x, e.amount.y);
        changed = true;
        done = ++eventFrame_ >= e.frames;
        break;
      case ScriptEvent::Kind::kPan:
        camera_ = pan(camera_, e.amount);
        changed = true;
        done = ++eventFrame_ >= e.frames;
        break;
      case ScriptEvent::Kind::kZoom:
        camera_ = zoom(camera_, e.factor);
        changed = true;
        done = ++eventFrame_ >= e.frames;
        break;
      case ScriptEvent::Kind::kView:
        if (e.patientView && !levels_.scene().volume.patientFrame.value_or(false))
          fail("the volume has no patient frame (its header names none; volume.patient_frame sets one)");
        camera_ = e.patientView ? patientView(camera_, *e.patientView) : axisView(camera_, e.view, *home_.up);
        changed = true;
        break;
      case ScriptEvent::Kind::kReset:
        camera_ = home_;
        changed = true;
        break;
      case ScriptEvent::Kind::kSet: {
        Scene next = withSettings(e.settings);
        for (const auto& [key, value] : e.settings.items()) {
          if (key == "camera" || key.starts_with("camera.")) camera_ = next.camera;
        }
        next.camera = levels_.scene().camera;
        edited_ = next;
        pending_ = next;
        changed = true;
        break;
      }
      case ScriptEvent::Kind::kAddPoint:
        addPoint(edited_.transferFunction, e.point);
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kMovePoint:
        movePoint(edited_.transferFunction, e.index, e.point.value, e.point.rgba.a);
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kColourPoint:
        recolourPoint(edited_.transferFunction, e.index, glm::dvec3(e.point.rgba));
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kDeletePoint:
        deletePoint(edited_.transferFunction, e.index);
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kIdle: done = ++eventFrame_ >= e.frames; break;
      case ScriptEvent::Kind::kStill:
        done = lastStage_ == Stage::kIdle && fullCurrent_ && levels_.nextUnbuilt() < 0;
        break;
      case ScriptEvent::Kind::kScreenshot: writeScreenshot(e.path); break;
      case ScriptEvent::Kind::kSaveScene: saveScene(e.path); break;
      case ScriptEvent::Kind::kErrorEstimate: estimateError(); break;
      case ScriptEvent::Kind::kBorder: {
        if (!edited_.animation) fail("the scene has no animation");
        const anim::TransitionSettings* transition = levels_.transitionSettings();
        if (!transition) {
          bool anyBuilt = false;
          for (int level = 0; level < levels_.count(); ++level) anyBuilt |= levels_.built(level);
          if (anyBuilt) fail("the transition animates no voxel: it has no level border");
          done = false;  // no renderer yet to say where the borders are: the next frame builds one
          break;
        }
        if (const std::optional<uint32_t> k = nextBorderK(*transition, edited_.animation->k, e.direction)) {
          edited_.animation->k = *k;
          pending_ = edited_;
          changed = true;
        }
        break;
      }
      case ScriptEvent::Kind::kHistogramRectangle:
        selectHistogramRegion(edited_, draggedRegion({e.region.x, e.region.y}, {e.region.z, e.region.w}, false));
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kHistogramDisc:
        selectHistogramRegion(edited_, HistogramDisc{{e.region.x, e.region.y}, e.region.z});
        pending_ = edited_;
        break;
      case ScriptEvent::Kind::kPick:
        if (!pickNeighbourhood(e.amount, e.factor))
          fail("no voxel with opacity above ", kPickOpacity, " on the ray of pixel (", e.amount.x, ", ", e.amount.y,
               ")");
        break;
      case ScriptEvent::Kind::kResize:
        window_.setSize(int(e.amount.x), int(e.amount.y));
        done = window_.framebufferSize() == glm::ivec2(e.amount) && levels_.scene().image.width == int(e.amount.x) &&
               levels_.scene().image.height == int(e.amount.y);
        break;
    }
  } catch (const Error& error) {
    fail("script ", describe(e), ": ", error.what());
  }
  if (pending_) pendingEvent_ = e;  // a refused edit names its event
  if (done) {
    ++event_;
    eventFrame_ = 0;
  }
  return changed;
}

void Viewer::writeFramesLog() const {
  app::writeJson(*options_.framesLog, {{"device", context_.driverDescription()},
                                       {"budget_ms", policy_.budgetMs},
                                       {"full_quality_after_input_ms", stillMs_},
                                       {"edits_rebuilt", rebuilds_},
                                       {"error_estimates", estimates_},
                                       {"frames", log_}});
}

}  // namespace voltra::view
