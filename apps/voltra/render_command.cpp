#include "render_command.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "gpu/context.hpp"
#include "histogram_command.hpp"
#include "io/image_writer.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "render/target_error.hpp"
#include "report.hpp"
#include "scene/output_precision.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"
#include "scene_setup.hpp"

namespace voltra::app {
namespace {

bool finiteImage(const std::vector<float>& rgba) {
  return std::all_of(rgba.begin(), rgba.end(), [](float v) { return std::isfinite(v); });
}

OutputPrecision outputPrecision(const std::string& path) {
  const int bits = io::imageBits(path);
  return bits == 8 ? OutputPrecision::kEightBit : bits == 16 ? OutputPrecision::kSixteenBit : OutputPrecision::kFloat;
}

nlohmann::json thresholdJson(std::optional<double> threshold) {
  return threshold ? nlohmann::json(*threshold) : nlohmann::json(false);
}

nlohmann::json errorEstimateJson(const render::ErrorEstimate& estimate) {
  nlohmann::json sources = nlohmann::json::object();
  for (const render::SourceEstimate& s : estimate.sources) {
    sources[s.name] = {{"rmse", s.size.rmse},
                       {"max_abs", s.size.maxAbs},
                       {"extra_ms", s.extraMs},
                       {"extra_gpu_ms", s.extraGpuMs},
                       {"how", s.how}};
  }
  return {{"rmse", estimate.rmse},
          {"max_abs", estimate.maxAbs},
          {"by_source", sources},
          {"extra_ms", estimate.extraMs},
          {"extra_gpu_ms", estimate.extraGpuMs},
          {"half_step", estimate.step},
          {"estimator",
           "per source, one more render with that setting changed (by_source: how); signed terms add per RGB value, "
           "jitter's noise in quadrature"}};
}

nlohmann::json targetJson(const render::TargetResult& target, const Scene& chosen, double rmse, bool thresholdNamed) {
  nlohmann::json trials = nlohmann::json::array();
  for (const render::TargetTrial& t : target.trials) {
    trials.push_back({{"step", t.step},
                      {"early_termination", thresholdJson(t.earlyTermination)},
                      {"estimate_rmse", t.estimateRmse},
                      {"gpu_ms", t.gpuMs},
                      {"samples", t.samples}});
  }
  return {{"target", rmse},
          {"met", target.met},
          {"step", chosen.step},
          {"early_termination", thresholdJson(chosen.earlyTermination)},
          {"early_termination_from", thresholdNamed ? "the scene" : "the search"},
          {"gpu_ms", target.frame.gpuMs},
          {"samples", target.frame.samples},
          {"estimate_rmse", target.estimate.rmse},
          {"search_ms", target.searchMs},
          {"search_gpu_ms", target.searchGpuMs},
          {"trials", trials}};
}

}  // namespace

void addGpuOptions(CLI::App& command, GpuOptions& options) {
  command.add_option("--device", options.device,
                     "Vulkan device name (substring); default $VOLTRA_DEVICE, else the first");
  command.add_flag("--validation", options.validation,
                   "enable Vulkan validation layers; any message fails the command");
}

void addRenderCommand(CLI::App& app, RenderOptions& options, GpuOptions& gpu) {
  CLI::App* render = app.add_subcommand("render", "render a scene (default: the built-in demo) to an image");
  render->add_option(
      "scene", options.scene,
      "scene file (*.json), or a volume file or folder to show with default settings; none: the built-in demo");
  render
      ->add_option("--set", options.overrides, "override a scene key, e.g. --set step=0.25 --set camera.eye=[0,0,300]")
      ->take_all();
  render->add_option("-o,--output", options.output, "output image: .png, .exr (linear float) or .tiff")->required();
  render->add_option("--report", options.report, "write a JSON report (timings, samples, bricks, settings)");
  render->add_option("--frames", options.frames, "render N frames, orbiting the camera")->check(CLI::Range(1, 100000));
  render->add_option("--orbit-deg", options.orbitDeg, "azimuth step per frame in degrees")
      ->check(CLI::Range(-360.0, 360.0));
  render->add_flag("--error-estimate", options.errorEstimate,
                   "also estimate the image's error, source by source (step, early termination, tables, jitter, "
                   "the output's rounding), and report it");
  render->add_option("--target-rmse", options.targetRmse,
                     "render at the cheapest step (and early termination, unless the scene names it) whose estimated "
                     "RMSE on RGB is at most E; reports the choice and its estimate");
  addGpuOptions(*render, gpu);
}

int runRender(const RenderOptions& options, const GpuOptions& gpu) {
  Stopwatch total;
  io::checkImagePath(options.output);
  if (options.targetRmse && !(*options.targetRmse > 0.0 && std::isfinite(*options.targetRmse)))
    fail("--target-rmse ", *options.targetRmse, ": must be a positive RMSE, e.g. 1e-3");
  PreparedScene prepared = prepareScene(options.scene, options.overrides);
  if (prepared.scene.histogramImage()) return runHistogramRender(options, prepared, total.elapsedMs());
  Scene scene = prepared.scene;
  const Volume& volume = prepared.volume.volume;
  // The estimate's sources (step, early termination, tables, jitter) are the raycaster's.
  if ((options.errorEstimate || options.targetRmse) && !scene.hasRaycast()) {
    fail(options.targetRmse ? "--target-rmse" : "--error-estimate",
         " estimates the raycaster's error; render_mode \"splats\" has no raycast");
  }
  const OutputPrecision precision = outputPrecision(options.output);
  const bool thresholdNamed = !scene.earlyTerminationAuto;
  resolveEarlyTermination(scene, precision);

  gpu::Context context({.validation = gpu.validation, .deviceName = gpu.device});
  // The error estimate renders more frames; a target search many.
  const int expectedFrames = options.targetRmse ? 0 : options.frames + (options.errorEstimate ? 1 : 0);
  render::Renderer renderer(context, scene, volume, {.expectedFrames = expectedFrames});
  std::optional<render::TargetResult> target;
  if (options.targetRmse) {
    target = render::renderToTarget(
        renderer, scene.camera, {.rmse = *options.targetRmse, .thresholdFixed = thresholdNamed, .output = precision});
    if (!target->met) {
      log::warning("no setting met the target RMSE ", *options.targetRmse, "; the most accurate tried (estimated ",
                   target->estimate.rmse, ") is rendered");
    }
  }
  std::vector<double> frameMs;
  render::Frame first;
  double firstFrameMs = 0.0;
  for (int i = 0; i < options.frames; ++i) {
    Stopwatch frameTime;
    render::Frame frame = renderer.render(orbitCamera(scene.camera, options.orbitDeg * i));
    frameMs.push_back(frame.gpuMs);
    if (i == 0) {
      firstFrameMs = frameTime.elapsedMs();
      if (!finiteImage(frame.rgba)) fail("the rendered image has non-finite pixels (a renderer bug; please report it)");
      first = std::move(frame);
    }
  }
  std::optional<render::ErrorEstimate> estimate;
  if (target) {
    estimate = target->estimate;  // of the same image: the search rendered it at these settings
  } else if (options.errorEstimate) {
    estimate = render::estimateError(renderer, first, scene.camera, precision);
  }
  if (context.validationLog().count() > 0) {
    fail("Vulkan validation reported ", context.validationLog().count(), " message(s); the image was not written");
  }
  io::writeImage(options.output, first.width, first.height, first.rgba);

  if (options.report) {
    const auto& stats = renderer.stats();
    nlohmann::json passes = nlohmann::json::object();
    for (const render::PassTime& pass : first.passes) passes[pass.name + "_ms"] = pass.ms;
    nlohmann::json report = {
        {"device", context.driverDescription()},
        {"gpu_ms", frameMs[0]},
        {"upload_ms", stats.uploadMs},
        {"load_ms", prepared.loadMs},
        {"warm_up_ms", stats.warmUpMs},
        {"first_frame_ms", stats.uploadMs + stats.warmUpMs + firstFrameMs},
        {"passes", passes},
        {"splats_drawn", first.splatsDrawn},
        {"splats_reused", first.splatsReused},
        {"splat_stacks", first.splatStacks},
        {"lines_drawn", first.linesDrawn},
        {"samples", first.samples},
        {"bricks_total", stats.bricksTotal},
        {"bricks_skipped", stats.bricksTotal - stats.bricksResident},
        {"tiles_run", first.tilesRun},
        {"tiles_total", first.tilesTotal},
        {"device_memory_bytes", stats.deviceBytes},
        {"transfer_function_read", renderer.variant().exactTransfer ? "exact" : "table"},
        {"non_finite_voxels", prepared.volume.nonFiniteVoxels},
        {"settings", sceneToJson(renderer.settings())},
    };
    if (options.frames > 1) {
      report["frames"] = frameMs;
      report["median_gpu_ms"] = median(frameMs, 1);
      report["orbit_deg"] = options.orbitDeg;
    }
    if (estimate) report["error_estimate"] = errorEstimateJson(*estimate);
    if (target) report["target_rmse"] = targetJson(*target, renderer.scene(), *options.targetRmse, thresholdNamed);
    report["total_ms"] = total.elapsedMs();
    writeJson(*options.report, report);
  }
  if (target) {
    // The choice is the point of --target-rmse: said without --report too.
    const Scene& chosen = renderer.scene();
    std::printf(
        "target RMSE %.3g %s: step %.4g, early termination %s, estimated RMSE %.3g, %.2f ms GPU (search %.0f ms)\n",
        *options.targetRmse, target->met ? "met" : "not met", chosen.step,
        chosen.earlyTermination ? concat(*chosen.earlyTermination).c_str() : "off", target->estimate.rmse, frameMs[0],
        target->searchMs);
  }
  log::info("rendered ", options.output, " in ", frameMs[0], " ms GPU");
  return 0;
}

}  // namespace voltra::app
