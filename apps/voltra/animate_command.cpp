#include "animate_command.hpp"

#include <cmath>

#include "anim/frame_steps.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "frame_progress.hpp"
#include "frame_sink.hpp"
#include "gpu/context.hpp"
#include "render/renderer.hpp"
#include "report.hpp"
#include "scene/output_precision.hpp"
#include "scene/scene_json.hpp"
#include "scene_setup.hpp"
#include "study/progress.hpp"

namespace voltra::app {
namespace {

// More frames than steps of t would only repeat frames.
constexpr int64_t kMaxFrames = int64_t(kTransitionSteps) + 1;

// t rounded to its step k (D11), as the scene's `animation.t` is.
uint32_t stepOf(double t, const char* option) {
  if (!(t >= 0.0 && t <= 1.0)) fail(option, " ", t, ": must be a transition parameter t in [0, 1]");
  return uint32_t(std::llround(t * double(kTransitionSteps)));
}

OutputPrecision precisionOf(int bits) {
  return bits == 8 ? OutputPrecision::kEightBit : bits == 16 ? OutputPrecision::kSixteenBit : OutputPrecision::kFloat;
}

bool finiteImage(const std::vector<float>& rgba) {
  return std::all_of(rgba.begin(), rgba.end(), [](float v) { return std::isfinite(v); });
}

}  // namespace

void addAnimateCommand(CLI::App& app, AnimateOptions& options, GpuOptions& gpu) {
  CLI::App* animate =
      app.add_subcommand("animate", "render the frames of a scene's transition to an MP4 or numbered images");
  animate->add_option("scene", options.scene, "scene file (*.json) with an \"animation\" key");
  animate->add_option("--set", options.overrides, "override a scene key, e.g. --set animation.degree=3")->take_all();
  animate->add_option("--frames", options.frames, "number of frames N (the first at --from, the last at --to)")
      ->required();
  animate
      ->add_option("-o,--output", options.output,
                   "out.mp4 (H.264), or numbered images with one %d: frames_%04d.png, .exr or .tiff")
      ->required();
  animate->add_option("--report", options.report, "write a JSON report: per frame k, t, pass times, splats drawn");
  animate->add_option("--fps", options.fps, "frames per second of the video (default 30)");
  animate->add_option("--from", options.from, "t of the first frame (default 0)");
  animate->add_option("--to", options.to, "t of the last frame (default 1)");
  addGpuOptions(*animate, gpu);
}

int runAnimate(const AnimateOptions& options, const GpuOptions& gpu) {
  Stopwatch total;
  if (options.frames < 1 || options.frames > kMaxFrames)
    fail("--frames ", options.frames, ": an animation has 1 to 2^24 + 1 frames");
  if (!(std::isfinite(options.fps) && options.fps > 0.0 && options.fps <= 1000.0))
    fail("--fps ", options.fps, ": must be in (0, 1000] frames per second");
  const uint32_t k0 = stepOf(options.from, "--from"), k1 = stepOf(options.to, "--to");
  // The outputs' names before anything loads, so that a bad one costs nothing.
  checkFrameOutput(options.output);
  if (options.report) {
    const std::filesystem::path report(*options.report);
    std::error_code ec;
    if (report.has_parent_path() && !std::filesystem::is_directory(report.parent_path(), ec))
      fail("report '", report.string(), "': folder '", report.parent_path().string(), "' does not exist");
  }
  PreparedScene prepared = prepareScene(options.scene, options.overrides);
  Scene scene = prepared.scene;
  if (!scene.animation) {
    fail(options.scene ? concat("scene '", *options.scene, "'") : std::string("the built-in demo"),
         " has no \"animation\" key: voltra animate renders a transition (docs/transitions.md)");
  }
  if (scene.histogramImage()) {
    fail("render_mode \"", nameOf(scene.renderMode),
         "\" draws a chart of the histogram; voltra animate renders the transition (render_mode \"hybrid\")");
  }
  const std::vector<uint32_t> steps = anim::frameSteps(k0, k1, options.frames);
  FrameSink sink(options.output, scene.image.width, scene.image.height, options.fps);
  resolveEarlyTermination(scene, precisionOf(sink.bits()));

  gpu::Context context({.validation = gpu.validation, .deviceName = gpu.device});
  render::Renderer renderer(context, scene, prepared.volume.volume, {.expectedFrames = int(options.frames)});
  FrameProgress progress(int(options.frames), Progress::stderrIsTerminal());
  nlohmann::json frames = nlohmann::json::array();
  std::vector<double> gpuMs, frameMs;
  Stopwatch rendering;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Stopwatch frameTime;
    renderer.setAnimationStep(steps[i]);
    const render::Frame frame = renderer.render();
    if (!finiteImage(frame.rgba)) fail("frame ", i, " has non-finite pixels (a renderer bug; please report it)");
    if (context.validationLog().count() > 0) {
      fail("Vulkan validation reported ", context.validationLog().count(), " message(s) at frame ", i,
           "; nothing was written");
    }
    sink.add(int(i), frame.rgba);
    nlohmann::json passes = nlohmann::json::object();
    for (const render::PassTime& pass : frame.passes) passes[pass.name + "_ms"] = pass.ms;
    frames.push_back({{"k", steps[i]},
                      {"t", double(steps[i]) / double(kTransitionSteps)},
                      {"gpu_ms", frame.gpuMs},
                      {"passes", passes},
                      {"splats_drawn", renderer.stats().splatsDrawn},
                      {"splats_reused", frame.splatsReused},
                      {"splat_stacks", frame.splatStacks}});
    gpuMs.push_back(frame.gpuMs);
    frameMs.push_back(frameTime.elapsedMs());
    progress.frameDone(int(i + 1), rendering.elapsedMs());
  }
  progress.finish();
  sink.finish();

  if (options.report) {
    const auto& stats = renderer.stats();
    nlohmann::json report = {
        {"device", context.driverDescription()},
        {"output", options.output},
        {"frame_count", options.frames},
        {"from_k", k0},
        {"to_k", k1},
        {"fps", options.fps},
        {"frames", frames},
        {"median_gpu_ms", median(gpuMs)},
        {"median_frame_ms", median(frameMs)},
        {"mean_gpu_ms", mean(gpuMs)},
        {"upload_ms", stats.uploadMs},
        {"warm_up_ms", stats.warmUpMs},
        {"load_ms", prepared.loadMs},
        {"settings", sceneToJson(renderer.settings())},
    };
    if (sink.isVideo()) report["encoder"] = sink.encoder();
    report["total_ms"] = total.elapsedMs();
    writeJson(*options.report, report);
  }
  log::info("wrote ", options.frames, " frames to ", options.output, " in ", total.elapsedMs(), " ms");
  return 0;
}

}  // namespace voltra::app
