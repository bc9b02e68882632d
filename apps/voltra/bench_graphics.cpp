#include "bench_graphics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

#include "core/stopwatch.hpp"
#include "io/volume_source.hpp"
#include "render/renderer.hpp"
#include "report.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"

namespace voltra::app {
namespace {

struct GraphicsRow {
  std::string name;
  nlohmann::json document;
  const Volume* volume = nullptr;  // null: the document's own (generated) volume
};

// A million voxels of one value, all visible, at 4 pixels per voxel unit (512^2, orthographic).
nlohmann::json millionSplats(const char* kernel, const char* blend) {
  nlohmann::json document = nlohmann::json::parse(R"({
    "volume": {"generate": "constant", "size": [100, 100, 100], "value": 0.5},
    "render_mode": "splats", "window": [0, 1],
    "transfer_function": {"points": [[0, 0.9, 0.6, 0.3, 0.05], [1, 0.9, 0.6, 0.3, 0.05]]},
    "camera": {"projection": "orthographic", "eye": [140, 120, 180], "target": [50, 50, 50], "up": [0, 1, 0],
               "ortho_height": 128},
    "image": {"width": 512, "height": 512}})");
  // Flat squares are one projected voxel unit wide, Gaussians 2.5: both 4 pixels here.
  document["splats"] = {{"kernel", kernel}, {"blend", blend}, {"size", std::string(kernel) == "flat" ? 1.0 : 0.4}};
  return document;
}

// 2048 helices of 32 segments through a transparent 128^3 volume.
nlohmann::json lines() {
  nlohmann::json polylines = nlohmann::json::array();
  for (int line = 0; line < 2048; ++line) {
    nlohmann::json points = nlohmann::json::array();
    const double angle = 2.0 * std::numbers::pi * line / 2048.0;
    const double radius = 20.0 + 40.0 * ((line * 37) % 101) / 100.0;
    for (int p = 0; p <= 32; ++p) {
      const double a = angle + p * 0.2;
      points.push_back({64.0 + radius * std::cos(a), 4.0 + 120.0 * p / 32.0, 64.0 + radius * std::sin(a)});
    }
    polylines.push_back({{"points", points}, {"color", {0.9, 0.5 + 0.5 * std::sin(angle), 0.3, 1.0}}});
  }
  return {{"volume", {{"generate", "sphere"}, {"size", {128, 128, 128}}}},
          {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}}}},
          {"lines", {{"polylines", polylines}}},
          {"image", {{"width", 512}, {"height", 512}}}};
}

// The workload's transfer function over a generated 128^3 volume of the same shape.
nlohmann::json halfAndHalf(const nlohmann::json& workload, const char* renderMode) {
  nlohmann::json document = workload;
  document["volume"] = {{"generate", "blobs"}, {"size", {128, 128, 128}}, {"type", "uint8"}};
  document["camera"] = {{"projection", "orthographic"},
                        {"eye", {204.95, 166.6, 308.14}},
                        {"target", {64, 64, 64}},
                        {"up", {0, 1, 0}},
                        {"ortho_height", 220.8}};
  document["shading"] = false;
  document["render_mode"] = renderMode;
  if (std::string(renderMode) == "hybrid") document["hybrid"] = {{"axis", "x"}, {"index", 64}};
  return document;
}

// The same 128^3 volume in transition to its 2D histogram, delayed by z, framed with it.
nlohmann::json transition(const nlohmann::json& workload, const nlohmann::json& delay) {
  nlohmann::json document = halfAndHalf(workload, "hybrid");
  document.erase("hybrid");
  document.erase("camera");
  document["animation"] = {{"to", "histogram2d"}, {"degree", 3}, {"delay", {{"attribute", "z"}, {"value", delay}}}};
  return document;
}

Scene withDefaults(Scene scene, const Volume& volume) {
  resolveDefaults(scene, volume);
  return scene;
}

// How a transition draws its arrived splats: as stacks (the default), one by one into an
// image kept between frames, or one by one every frame (splats.stacks, splats.reuse_arrived).
enum class Arrived { kStacked, kReused, kDrawn };

const char* nameOf(Arrived arrived) {
  switch (arrived) {
    case Arrived::kStacked: return "arrived stacked";
    case Arrived::kReused: return "arrived reused";
    case Arrived::kDrawn: return "all drawn";
  }
  return "?";
}

nlohmann::json transitionDocument(const nlohmann::json& workload, const nlohmann::json& delay, Arrived arrived,
                                  std::optional<int> budget) {
  nlohmann::json document = transition(workload, delay);
  document["splats"] = {{"stacks", arrived == Arrived::kStacked}, {"reuse_arrived", arrived == Arrived::kReused}};
  if (budget) document["splats"]["budget"] = *budget;
  return document;
}

// The transition of `delay`, its generated volume and a renderer drawing the arrived as
// `arrived` says, under a splat budget where one is given.
struct TransitionRun {
  TransitionRun(gpu::Context& context, const nlohmann::json& workload, const nlohmann::json& delay, Arrived arrived,
                std::optional<int> budget = std::nullopt)
      : document(transitionDocument(workload, delay, arrived, budget)),
        own(io::loadVolume(parseScene(document, ".").volume)),
        scene(withDefaults(parseScene(document, "."), own.volume)),
        renderer(context, scene, own.volume) {}
  nlohmann::json document;
  io::LoadedVolume own;
  Scene scene;
  render::Renderer renderer;
};

// A fixed-camera sequence of `count` frames from t = 0 to 1, as `voltra animate` renders it:
// the mean and the largest frame, with the arrived splats drawn as `arrived` says.
nlohmann::json runSequence(gpu::Context& context, const nlohmann::json& workload, const nlohmann::json& delay,
                           int count, Arrived arrived) {
  TransitionRun run(context, workload, delay, arrived);
  render::Renderer& renderer = run.renderer;
  std::vector<double> gpuMs;
  std::size_t drawn = 0, reused = 0, stacks = 0;
  for (int i = 0; i < count; ++i) {
    renderer.setAnimationStep(uint32_t(std::llround(double(i) / double(count - 1) * double(kTransitionSteps))));
    const render::Frame frame = renderer.render();
    gpuMs.push_back(frame.gpuMs);
    drawn += frame.splatsDrawn;
    reused += frame.splatsReused;
    stacks += frame.splatStacks;
  }
  const std::string delayName = delay.is_string() ? "d_opt" : "d=" + delay.dump();
  char name[80];
  std::snprintf(name, sizeof name, "128^3 animate %s, %d frames, %s", delayName.c_str(), count, nameOf(arrived));
  const double meanMs = mean(gpuMs);
  const double maxMs = *std::max_element(gpuMs.begin(), gpuMs.end());
  std::printf("%-46s %10.1f mean %10.1f max %12zu splats %12zu reused %10zu stacks\n", name, meanMs, maxMs, drawn,
              reused, stacks);
  std::fflush(stdout);
  return {{"configuration", name},
          {"render_mode", nameOf(run.scene.renderMode)},
          {"sequence",
           {{"frames", count},
            {"delay", delay},
            {"arrived", nameOf(arrived)},
            {"mean_gpu_ms", meanMs},
            {"max_gpu_ms", maxMs},
            {"splats_drawn", drawn},
            {"splats_reused", reused},
            {"splat_stacks", stacks}}},
          {"image", {run.scene.image.width, run.scene.image.height}}};
}

// The frame without delay at t = 1/2 (every voxel in flight) under splat budgets: its time
// against the error of its RGB to the frame with every splat, in [0, 1] (docs/transitions.md,
// "A splat budget").
void runBudgetRows(gpu::Context& context, const nlohmann::json& workload, int frames, nlohmann::json& results) {
  const uint32_t k = kTransitionSteps / 2;
  TransitionRun full(context, workload, 0, Arrived::kStacked);
  full.renderer.setAnimationStep(k);
  const render::Frame all = full.renderer.render();
  for (const int budget : {262144, 65536, 16384}) {
    TransitionRun run(context, workload, 0, Arrived::kStacked, budget);
    run.renderer.setAnimationStep(k);
    std::vector<double> gpuMs;
    render::Frame frame;
    for (int i = 0; i < frames; ++i) {
      frame = run.renderer.render();
      gpuMs.push_back(frame.gpuMs);
    }
    double squares = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = double(frame.rgba[i + c]) - double(all.rgba[i + c]);
        squares += d * d;
        largest = std::max(largest, std::abs(d));
      }
    }
    const double rmse = std::sqrt(squares / (0.75 * double(frame.rgba.size())));
    char name[80];
    std::snprintf(name, sizeof name, "128^3 transition d=0 t=0.50, budget %d", budget);
    const double medianMs = median(gpuMs, 1);
    std::printf("%-46s %10.1f ms %12zu splats %8.2f/255 RMSE %8.1f/255 max\n", name, medianMs, frame.splatsDrawn,
                255.0 * rmse, 255.0 * largest);
    std::fflush(stdout);
    results.push_back({{"configuration", name},
                       {"render_mode", nameOf(run.scene.renderMode)},
                       {"budget",
                        {{"budget", budget},
                         {"t", 0.5},
                         {"delay", 0},
                         {"median_gpu_ms", medianMs},
                         {"splats_drawn", frame.splatsDrawn},
                         {"all_splats", all.splatsDrawn},
                         {"rmse", rmse},
                         {"max_abs", largest}}},
                       {"image", {run.scene.image.width, run.scene.image.height}}});
  }
}

// Frames of one transition at t in {0, 1/4, 1/2, 1}: the rows of the transition target
// (one renderer per delay; only the step changes between rows; each frame drawn whole, as
// after a camera move, the arrived as stacks), then fixed-camera sequences with the arrived
// stacked, reused between frames and all drawn, and the frame in flight under splat budgets.
void runTransitionRows(gpu::Context& context, const nlohmann::json& workload, int frames, bool quick,
                       nlohmann::json& results) {
  const std::vector<nlohmann::json> delays =
      quick ? std::vector<nlohmann::json>{"optimal"} : std::vector<nlohmann::json>{0, "optimal"};
  for (const nlohmann::json& delay : delays) {
    TransitionRun run(context, workload, delay, Arrived::kStacked);
    render::Renderer& renderer = run.renderer;
    const Scene& scene = run.scene;
    for (const double t : quick ? std::vector<double>{0.5} : std::vector<double>{0.0, 0.25, 0.5, 1.0}) {
      renderer.setAnimationStep(uint32_t(std::llround(t * double(kTransitionSteps))));
      std::vector<double> gpuMs;
      std::map<std::string, std::vector<double>> passMs;
      render::Frame frame;
      for (int i = 0; i < frames; ++i) {
        frame = renderer.render();
        gpuMs.push_back(frame.gpuMs);
        for (const render::PassTime& pass : frame.passes) passMs[pass.name].push_back(pass.ms);
      }
      nlohmann::json passes = nlohmann::json::object();
      for (const auto& [name, ms] : passMs) passes[name + "_ms"] = median(ms, 1);
      const auto pass = [&](const char* name) { return passes.value(std::string(name) + "_ms", 0.0); };
      const std::string delayName = delay.is_string() ? "d_opt" : "d=" + delay.dump();
      char name[64];
      std::snprintf(name, sizeof name, "128^3 transition %s t=%.2f", delayName.c_str(), t);
      const double medianMs = median(gpuMs, 1);
      std::printf("%-26s %10.1f %10.1f %10.1f %10.1f %12zu %8zu %8zu stacks\n", name, medianMs, pass("splats"),
                  pass("lines"), pass("raycast"), frame.splatsDrawn, frame.linesDrawn, frame.splatStacks);
      std::fflush(stdout);
      results.push_back({{"configuration", name},
                         {"render_mode", nameOf(scene.renderMode)},
                         {"transition",
                          {{"t", t},
                           {"delay", renderer.scene().animation->delay.value
                                         ? nlohmann::json(*renderer.scene().animation->delay.value)
                                         : nlohmann::json("optimal")}}},
                         {"median_gpu_ms", medianMs},
                         {"median_passes", passes},
                         {"splats_drawn", frame.splatsDrawn},
                         {"splat_stacks", frame.splatStacks},
                         {"lines_drawn", frame.linesDrawn},
                         {"image", {scene.image.width, scene.image.height}}});
    }
  }
  for (const nlohmann::json& delay : delays) {
    for (const Arrived arrived : {Arrived::kStacked, Arrived::kReused, Arrived::kDrawn})
      results.push_back(runSequence(context, workload, delay, quick ? 6 : 16, arrived));
  }
  if (!quick) runBudgetRows(context, workload, frames, results);
}

}  // namespace

nlohmann::json runGraphicsBench(gpu::Context& context, const nlohmann::json& workload, const Volume& volume, int frames,
                                bool quick) {
  // The raycast row first: on lavapipe, a raycast-only renderer created after renderers that
  // drew splats or lines reads near-zero GPU timestamps for its dispatch (its image is right).
  std::vector<GraphicsRow> rows = {{"128^3 raycast", halfAndHalf(workload, "raycast")},
                                   {"1M flat splats, 4 px", millionSplats("flat", "unsorted")},
                                   {"2048 lines x 32", lines()},
                                   {"128^3 splats", halfAndHalf(workload, "splats")},
                                   {"128^3 hybrid at x/2", halfAndHalf(workload, "hybrid")}};
  if (!quick) {
    rows.insert(rows.begin() + 2, {{"1M Gaussian splats, 4 px", millionSplats("gaussian", "unsorted")},
                                   {"1M sorted splats, 4 px", millionSplats("flat", "sorted")},
                                   {"1M OIT splats, 4 px", millionSplats("flat", "weighted_oit")}});
    nlohmann::json splats = workload;
    splats["render_mode"] = "splats";
    splats["shading"] = false;
    rows.push_back({"256^3 workload splats", splats, &volume});
  }
  std::printf("\n%-26s %10s %10s %10s %10s %12s %8s\n", "graphics", "median ms", "splats ms", "lines ms", "raycast ms",
              "splats", "lines");
  nlohmann::json results = nlohmann::json::array();
  for (const GraphicsRow& row : rows) {
    Scene scene = parseScene(row.document, ".");
    std::optional<io::LoadedVolume> own;
    if (!row.volume) own = io::loadVolume(scene.volume);
    const Volume& v = row.volume ? *row.volume : own->volume;
    resolveDefaults(scene, v);
    Stopwatch firstFrame;
    render::Renderer renderer(context, scene, v);
    std::vector<double> gpuMs;
    std::map<std::string, std::vector<double>> passMs;
    double firstMs = 0.0;
    render::Frame frame;
    for (int i = 0; i < frames; ++i) {
      frame = renderer.render();
      if (i == 0) firstMs = firstFrame.elapsedMs();
      gpuMs.push_back(frame.gpuMs);
      for (const render::PassTime& pass : frame.passes) passMs[pass.name].push_back(pass.ms);
    }
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : passMs) passes[name + "_ms"] = median(ms, 1);
    const double medianMs = median(gpuMs, 1);
    const auto pass = [&](const char* name) { return passes.value(std::string(name) + "_ms", 0.0); };
    std::printf("%-26s %10.1f %10.1f %10.1f %10.1f %12zu %8zu\n", row.name.c_str(), medianMs, pass("splats"),
                pass("lines"), pass("raycast"), frame.splatsDrawn, frame.linesDrawn);
    std::fflush(stdout);
    results.push_back({{"configuration", row.name},
                       {"render_mode", nameOf(scene.renderMode)},
                       {"median_gpu_ms", medianMs},
                       {"median_passes", passes},
                       {"first_frame_ms", firstMs},
                       {"splats_drawn", frame.splatsDrawn},
                       {"lines_drawn", frame.linesDrawn},
                       {"image", {scene.image.width, scene.image.height}}});
  }
  runTransitionRows(context, workload, frames, quick, results);
  return results;
}

}  // namespace voltra::app
