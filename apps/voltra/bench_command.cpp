#include "bench_command.hpp"

#include <cstdio>

#include "bench_graphics.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "gpu/context.hpp"
#include "io/volume_source.hpp"
#include "render/renderer.hpp"
#include "report.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"

namespace voltra::app {
namespace {

// The workload in voltra's terms (workload.md): opacity per voxel length, piecewise linear
// through raw values (0, 0), (20, 0), (60, .004), (120, .04), (200, .3), (255, .6).
nlohmann::json workloadDocument(const std::optional<std::string>& volumeFile) {
  nlohmann::json document = nlohmann::json::parse(R"({
    "window": [0, 255], "mode": "composite", "step": 0.5, "interpolation": "trilinear", "jitter": false,
    "transfer_function": {"points": [
      [0, 0.2, 0.4, 1.0, 0], [0.078431, 0.2, 0.4, 1.0, 0], [0.235294, 0.33617, 0.468085, 0.880851, 0.004],
      [0.470588, 0.540426, 0.570213, 0.702128, 0.04], [0.784314, 0.812766, 0.706383, 0.46383, 0.3],
      [1.0, 1.0, 0.8, 0.3, 0.6]]},
    "camera": {"projection": "orthographic", "eye": [409.9078, 333.2121, 616.2786], "target": [128, 128, 128],
               "up": [0, 1, 0], "ortho_height": 441.673},
    "image": {"width": 512, "height": 512, "background": [0, 0, 0, 1]},
    "shading": {"ka": 0.2, "kd": 0.7, "ks": 0.3, "shininess": 10}
  })");
  if (volumeFile) {
    document["volume"] = {{"file", *volumeFile}, {"dims", {256, 256, 256}}, {"type", "uint8"}};
  } else {
    document["volume"] = {{"generate", "blobs"}, {"size", {256, 256, 256}}, {"type", "uint8"}};
  }
  return document;
}

struct Configuration {
  std::string name;
  std::string mode;
  bool shading;
  bool skipping;
  double step;
  std::string valueAtlas = "auto";
  std::string atlasSlots = "auto";
};

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& options, GpuOptions& gpu) {
  CLI::App* bench = app.add_subcommand("bench", "benchmark the raycaster on the workload of ../shared/bench");
  bench->add_option("--volume", options.volume, "vol256.raw written by ../shared/bench/make_volume.py");
  bench->add_option("-o,--output", options.output, "write the results as JSON");
  bench->add_option("--frames", options.frames, "frames per configuration (median over all but the first)")
      ->check(CLI::Range(2, 1000));
  bench->add_flag("--quick", options.quick, "three configurations only");
  addGpuOptions(*bench, gpu);
}

int runBench(const BenchOptions& options, const GpuOptions& gpu) {
  std::vector<Configuration> configurations;
  for (double step : {1.0, 0.5, 0.25}) {
    for (bool skipping : {true, false}) {
      configurations.push_back({"composite unshaded", "composite", false, skipping, step});
      configurations.push_back({"composite shaded", "composite", true, skipping, step});
      configurations.push_back({"mip", "mip", false, skipping, step});
      if (step == 0.5 && skipping) {
        // The one-texel-per-voxel atlas beside the corner atlas "auto" picks for these.
        configurations.push_back({"composite unshaded", "composite", false, skipping, step, "voxels"});
        configurations.push_back({"mip", "mip", false, skipping, step, "voxels"});
        // A slot per brick beside the whole-volume slot "auto" picks for composite scenes.
        configurations.push_back({"composite unshaded", "composite", false, skipping, step, "auto", "per_brick"});
        configurations.push_back({"composite shaded", "composite", true, skipping, step, "auto", "per_brick"});
      }
    }
  }
  if (options.quick)
    configurations = {{"composite unshaded", "composite", false, true, 0.5},
                      {"composite shaded", "composite", true, true, 0.5},
                      {"mip", "mip", false, true, 0.5}};

  const nlohmann::json base = workloadDocument(options.volume);
  Scene template_ = parseScene(base, ".");
  io::LoadedVolume loaded = io::loadVolume(template_.volume);
  gpu::Context context({.validation = gpu.validation, .deviceName = gpu.device});
  std::printf("voltra bench on %s, %s\n", context.driverDescription().c_str(),
              options.volume ? options.volume->c_str() : "generated blobs (not the peers' exact volume)");
  std::printf("%-20s %-7s %-6s %-5s %5s %10s %10s %12s %10s %10s\n", "configuration", "atlas", "slots", "skip", "step",
              "median ms", "first ms", "M samples", "M samp/s", "bricks");
  nlohmann::json results = nlohmann::json::array();
  for (const Configuration& config : configurations) {
    nlohmann::json document = base;
    document["mode"] = config.mode;
    document["step"] = config.step;
    document["empty_space_skipping"] = config.skipping;
    document["value_atlas"] = config.valueAtlas;
    document["atlas_slots"] = config.atlasSlots;
    if (!config.shading) document["shading"] = false;
    Scene scene = parseScene(document, ".");
    resolveDefaults(scene, loaded.volume);
    Stopwatch firstFrame;
    render::Renderer renderer(context, scene, loaded.volume);
    std::vector<double> ms;
    uint64_t samples = 0;
    double firstMs = 0.0;
    for (int i = 0; i < options.frames; ++i) {
      render::Frame frame = renderer.render(orbitCamera(scene.camera, double(i)));
      if (i == 0) firstMs = firstFrame.elapsedMs();
      ms.push_back(frame.gpuMs);
      if (i == 1) samples = frame.samples;
    }
    const double medianMs = median(ms, 1);
    const auto& stats = renderer.stats();
    const std::string atlas(nameOf(renderer.plan().valueAtlas));
    const bool whole = renderer.plan().bricks.wholeVolume;
    std::printf("%-20s %-7s %-6s %-5s %5.2f %10.1f %10.1f %12.2f %10.1f %5zu/%zu\n", config.name.c_str(), atlas.c_str(),
                whole ? "volume" : "bricks", config.skipping ? "on" : "off", config.step, medianMs, firstMs,
                samples * 1e-6, samples * 1e-3 / medianMs, stats.bricksResident, stats.bricksTotal);
    std::fflush(stdout);
    results.push_back({{"configuration", config.name},
                       {"mode", config.mode},
                       {"shading", config.shading},
                       {"empty_space_skipping", config.skipping},
                       {"step", config.step},
                       {"value_atlas", atlas},
                       {"atlas_slots", whole ? "whole_volume" : "per_brick"},
                       {"frames_gpu_ms", ms},
                       {"median_gpu_ms", medianMs},
                       {"first_frame_ms", firstMs},
                       {"upload_ms", stats.uploadMs},
                       {"samples", samples},
                       {"msamples_per_s", samples * 1e-3 / medianMs},
                       {"bricks_total", stats.bricksTotal},
                       {"bricks_resident", stats.bricksResident}});
  }
  const nlohmann::json graphics = runGraphicsBench(context, base, loaded.volume, options.frames, options.quick);
  if (context.validationLog().count() > 0)
    fail("Vulkan validation reported ", context.validationLog().count(), " message(s)");
  if (options.output) {
    writeJson(*options.output, {{"device", context.driverDescription()},
                                {"volume", options.volume ? *options.volume : "generated blobs"},
                                {"image", "512x512"},
                                {"results", results},
                                {"graphics", graphics}});
  }
  return 0;
}

}  // namespace voltra::app
