#include "render_command.hpp"

#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "gpu/context.hpp"
#include "io/image_writer.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "report.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"
#include "scene_setup.hpp"

namespace voltra::app {
namespace {

bool finiteImage(const std::vector<float>& rgba) {
  return std::all_of(rgba.begin(), rgba.end(), [](float v) { return std::isfinite(v); });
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
                   "also render at half the step and report the estimated error of the image (Richardson)");
  addGpuOptions(*render, gpu);
}

int runRender(const RenderOptions& options, const GpuOptions& gpu) {
  Stopwatch total;
  io::checkImagePath(options.output);
  PreparedScene prepared = prepareScene(options.scene, options.overrides);
  const Scene& scene = prepared.scene;
  const Volume& volume = prepared.volume.volume;

  gpu::Context context({.validation = gpu.validation, .deviceName = gpu.device});
  // The error estimate renders a second frame.
  const int expectedFrames = options.frames + (options.errorEstimate ? 1 : 0);
  render::Renderer renderer(context, scene, volume, {.expectedFrames = expectedFrames});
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
  if (options.errorEstimate) estimate = render::estimateError(renderer, first, scene.camera);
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
    if (estimate) {
      report["error_estimate"] = {
          {"rmse", estimate->rmse},        {"max_abs", estimate->maxAbs},
          {"extra_ms", estimate->extraMs}, {"extra_gpu_ms", estimate->extraGpuMs},
          {"half_step", estimate->step},   {"estimator", "Richardson, order 2: 4/3 x |I(step) - I(step/2)| on RGB"}};
    }
    report["total_ms"] = total.elapsedMs();
    writeJson(*options.report, report);
  }
  log::info("rendered ", options.output, " in ", frameMs[0], " ms GPU");
  return 0;
}

}  // namespace voltra::app
