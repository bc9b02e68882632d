#include "study_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "gpu/context.hpp"
#include "io/polyline_reader.hpp"
#include "plot/log_chart.hpp"
#include "render/error_estimate.hpp"
#include "render/renderer.hpp"
#include "report.hpp"
#include "scene/output_precision.hpp"
#include "scene/scene_json.hpp"
#include "scene_setup.hpp"
#include "study/machine_info.hpp"
#include "study/peers.hpp"
#include "study/progress.hpp"
#include "study/reference.hpp"
#include "study/results.hpp"
#include "study/study_chart.hpp"
#include "study/sweep.hpp"
#include "study/target_picks.hpp"
#include "study/text_file.hpp"

namespace voltra::app {
namespace {

namespace fs = std::filesystem;

// The study measures images as rendered, in float: "auto" early termination takes the
// threshold of a float output.
constexpr OutputPrecision kStudyPrecision = OutputPrecision::kFloat;

struct PlannedConfiguration {
  Configuration configuration;
  std::string method;
  Scene scene;
};

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::vector<plot::ChartPoint> parseTargets(const std::vector<std::string>& texts) {
  std::vector<plot::ChartPoint> targets;
  for (const std::string& text : texts) {
    const auto colon = text.find(':');
    double ms = 0.0, rmse = 0.0;
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      std::size_t used = 0;
      ms = std::stod(text.substr(0, colon), &used);
      if (used != colon) throw std::invalid_argument("trailing");
      rmse = std::stod(text.substr(colon + 1), &used);
      if (used != text.size() - colon - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      fail("--target '", text, "': expected MS:RMSE, e.g. 50:1e-3");
    }
    if (!(ms > 0.0) || !(rmse > 0.0)) fail("--target '", text, "': both numbers must be > 0");
    targets.push_back({ms, rmse});
  }
  return targets;
}

// Every configuration's scene, parsed and resolved before any rendering, so that a bad
// key or value stops the study before it has written anything.
std::vector<PlannedConfiguration> planConfigurations(const Design& design, const nlohmann::json& document,
                                                     const fs::path& base, const Scene& baseScene,
                                                     const Volume& volume) {
  std::vector<PlannedConfiguration> planned;
  const nlohmann::json baseVolume = sceneToJson(baseScene)["volume"];
  for (std::size_t i = 0; i < design.configurations.size(); ++i) {
    const Configuration& configuration = design.configurations[i];
    nlohmann::json configured = document;
    std::string label;
    for (const Assignment& assignment : configuration.assignments) {
      label += (label.empty() ? "" : " ") + assignment.key + "=" + assignment.value;
      applyOverride(configured, assignment.key + "=" + assignment.value);
    }
    Scene scene;
    try {
      scene = parseScene(configured, base);
      io::loadSceneLines(scene);
    } catch (const Error& error) {
      fail("--sweep configuration ", i + 1, " (", label, "): ", error.what());
    }
    if (scene.histogramImage()) {
      fail("--sweep configuration ", i + 1, " (", label, "): render_mode \"", nameOf(scene.renderMode),
           "\" draws a chart of the histogram, which a study does not measure");
    }
    if (scene.animation) {
      fail("--sweep configuration ", i + 1, " (", label,
           "): animation: the study's reference renderer draws no transition, so its errors would measure the "
           "transition itself");
    }
    // What the base scene took from the file's header (CT window, patient view) holds for
    // every configuration: the file is loaded once.
    if (scene.volume.modality.empty()) scene.volume.modality = baseScene.volume.modality;
    if (!scene.volume.patientFrame) scene.volume.patientFrame = baseScene.volume.patientFrame;
    resolveDefaults(scene, volume);
    resolveEarlyTermination(scene, kStudyPrecision);
    if (sceneToJson(scene)["volume"] != baseVolume)
      fail("--sweep configuration ", i + 1, " changes the volume; a study renders one volume");
    planned.push_back({configuration, methodLabel(configuration), std::move(scene)});
  }
  return planned;
}

fs::path prepareOutputFolder(const std::string& output) {
  const fs::path folder(output);
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) fail("output '", output, "' exists and is not a folder");
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
    fail("cannot create the output folder '", output, "': ", ec ? ec.message() : "unknown error");
  return folder;
}

nlohmann::json sweepsJson(const Design& design) {
  nlohmann::json sweeps = nlohmann::json::array();
  for (const std::string& key : design.keys) {
    nlohmann::json values = nlohmann::json::array();
    for (const Configuration& configuration : design.configurations) {
      const std::string* value = configuration.find(key);
      if (!value) continue;
      const nlohmann::json parsed = assignmentValue({key, *value});
      if (std::find(values.begin(), values.end(), parsed) == values.end()) values.push_back(parsed);
    }
    sweeps.push_back({{"key", key}, {"values", values}});
  }
  return sweeps;
}

std::string sceneSummary(const Scene& scene, const std::string& name) {
  return concat(name, ": ", scene.volume.dims.x, "x", scene.volume.dims.y, "x", scene.volume.dims.z, " ",
                voxelTypeName(scene.volume.type), ", ", scene.image.width, "x", scene.image.height, " ",
                scene.camera.projection == Projection::kOrthographic ? "orthographic" : "perspective", ", ",
                nameOf(scene.mode), scene.shading.enabled ? ", shaded" : ", unshaded");
}

std::string configurationText(const Configuration& configuration) {
  std::string text;
  for (const Assignment& a : configuration.assignments) text += (text.empty() ? "" : " ") + a.key + "=" + a.value;
  return text;
}

// Every configuration, timed in `options.passes` passes over the whole design; its image
// (from the first pass) against its reference.
std::vector<StudyRow> measureRows(const std::vector<PlannedConfiguration>& planned,
                                  const std::vector<std::string>& referenceKeys, ReferenceStore& references,
                                  gpu::Context& context, const Volume& volume, const StudyOptions& options) {
  std::vector<double> weights;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (const PlannedConfiguration& p : planned) weights.push_back(1.0 / p.scene.step + 0.5);
  }
  Progress progress(weights, Progress::stderrIsTerminal());
  std::vector<StudyRow> rows;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (std::size_t i = 0; i < planned.size(); ++i) {
      const PlannedConfiguration& p = planned[i];
      const std::size_t item = std::size_t(pass) * planned.size() + i;
      const std::string label = configurationText(p.configuration) +
                                (options.passes > 1 ? concat(" (pass ", pass + 1, "/", options.passes, ")") : "");
      progress.begin(item, label);
      render::Renderer renderer(context, p.scene, volume);
      std::vector<double> framesMs;
      render::Frame first;
      for (int f = 0; f < options.frames; ++f) {
        render::Frame frame = renderer.render();
        framesMs.push_back(frame.gpuMs);
        if (f == 0 && pass == 0) first = std::move(frame);
      }
      const std::vector<float>& image = first.rgba;
      const std::uint64_t samples = first.samples;
      const double passMs = median(framesMs, framesMs.size() > 1 ? 1 : 0);
      if (pass == 0) {
        for (float v : image) {
          if (!std::isfinite(v)) {
            fail("configuration ", i + 1, " (", configurationText(p.configuration),
                 ") rendered non-finite pixels (a renderer bug; please report it)");
          }
        }
        StudyRow row{p.configuration, p.method, framesMs, {passMs}, passMs, {}, samples, 0, 0, referenceKeys[i], false};
        row.error = compareRgba(image, references.referenceFor(p.scene).rgba);
        row.bricksTotal = renderer.stats().bricksTotal;
        row.bricksSkipped = renderer.stats().bricksTotal - renderer.stats().bricksResident;
        if (options.errorEstimate) {
          const render::ErrorEstimate estimate = render::estimateError(renderer, first, p.scene.camera);
          row.estimate = RowEstimate{estimate.rmse, estimate.maxAbs, {}};
          for (const render::SourceEstimate& s : estimate.sources)
            row.estimate->bySource.push_back({s.name, s.size.rmse});
        }
        rows.push_back(std::move(row));
      } else {
        StudyRow& row = rows[i];
        row.passMediansMs.push_back(passMs);
        if (passMs < row.gpuMs) {
          row.gpuMs = passMs;
          row.framesMs = framesMs;
        }
      }
      const StudyRow& row = rows[i];
      progress.end(item,
                   concat(label, ": ", passMs, " ms, RMSE ", row.error.rmse, " (RGB ", row.error.rmseRgb, "), max abs ",
                          row.error.maxAbs, row.estimate ? concat(", estimated ", row.estimate->rmse) : std::string()));
    }
  }
  progress.finish();
  return rows;
}

void printFront(const std::vector<StudyRow>& rows, PlotMetric metric) {
  std::printf("Pareto front (%s against the reference, GPU ms):\n", plotMetricName(metric).c_str());
  std::vector<const StudyRow*> front;
  for (const StudyRow& row : rows) {
    if (row.pareto) front.push_back(&row);
  }
  std::sort(front.begin(), front.end(), [](const StudyRow* a, const StudyRow* b) { return a->gpuMs < b->gpuMs; });
  for (const StudyRow* row : front) {
    std::printf("  %10.2f ms  %10.3e  %s\n", row->gpuMs, metricOf(*row, metric),
                configurationText(row->configuration).c_str());
  }
}

nlohmann::json referenceRecordsJson(const ReferenceStore& references) {
  nlohmann::json records = nlohmann::json::array();
  for (const Reference* reference : references.all()) {
    nlohmann::json record = reference->record;
    record.erase("settings");  // the study's settings are below; the cache file keeps them
    record["reused_from_cache"] = reference->fromCache;
    records.push_back(record);
  }
  return records;
}

}  // namespace

void addStudyCommand(CLI::App& app, StudyOptions& options, GpuOptions& gpu) {
  CLI::App* study = app.add_subcommand(
      "study",
      "measure error against a converged reference versus GPU time over sweeps of scene settings.\n"
      "Each --sweep KEY=V1,V2,... names a scene key (dotted, as with --set) and its values; the\n"
      "configurations are the cartesian product of the sweeps. Without --sweep, the default design\n"
      "varies one factor at a time around the scene's settings (jitter flipped, the other\n"
      "interpolation, the other classification, skipping flipped, early termination off/0.95/0.99/0.999),\n"
      "each crossed with steps 4 ... 1/16 voxel: every method gets a curve at a fraction of the full\n"
      "product's cost. A method (a curve) is a configuration without its step. Writes DIR/study.csv\n"
      "(the swept keys, method, gpu_ms, rmse, rmse_rgb, max_abs, psnr, samples, pareto), DIR/study.json\n"
      "(the same, with settings, device, machine and references) and DIR/error_vs_time.png;\n"
      "references are cached in DIR as reference-KEY.exr and .json, so reruns skip them.");
  study->add_option(
      "scene", options.scene,
      "scene file (*.json), or a volume file or folder to show with default settings; none: the built-in demo");
  study
      ->add_option("--set", options.overrides,
                   "override a scene key for every configuration, e.g. --set image.width=128")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  // One value per occurrence, so that `--sweep step=1 scene.json` leaves the scene alone.
  study
      ->add_option("--sweep", options.sweeps,
                   "KEY=V1,V2,...: values of one scene key (repeatable; values are JSON or bare words)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  study->add_option("--steps", options.steps,
                    "steps of the default design, e.g. 2,1,0.5 (default 4,2,1,0.5,0.25,0.125,0.0625)");
  study->add_option("-o,--output", options.output, "output folder (created if missing)")->required();
  study
      ->add_option("--frames", options.frames,
                   "frames per configuration; the GPU time is their median without the first")
      ->check(CLI::Range(1, 1000));
  study
      ->add_option("--passes", options.passes,
                   "time every configuration in N passes over the design and keep its smallest median: on a shared "
                   "machine a burst of other work then spoils one pass, not the result")
      ->check(CLI::Range(1, 20));
  study
      ->add_option("--reference", options.reference,
                   "converged reference: cpu (double precision), gpu (checked once "
                   "against the CPU), auto (cpu up to 256x256 pixels)")
      ->check(CLI::IsMember({"auto", "cpu", "gpu"}));
  study->add_option("--reference-step", options.referenceStep, "step of the reference in voxels (default 1/32)")
      ->check(CLI::Range(1e-4, 1.0));
  study
      ->add_option("--reference-model", options.referenceModel,
                   "trilinear-post: the model's ground truth for every method (nearest and pre-classification show "
                   "their bias); as-configured: each method's own interpolation and classification")
      ->check(CLI::IsMember({"trilinear-post", "as-configured"}));
  study->add_option("--peers", options.peers,
                    "JSON of other renderers' points to overlay (scripts/peers_vtk.py writes one)");
  study->add_option("--plot-metric", options.plotMetric, "error on the plot's y axis and for the Pareto front")
      ->check(CLI::IsMember({"rmse_rgb", "rmse"}));
  study->add_option("--target", options.targets, "MS:RMSE point to mark on the plot, e.g. 50:1e-3 (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  study->add_flag("--error-estimate", options.errorEstimate,
                  "also record each configuration's own error estimate (as voltra render --error-estimate) and plot "
                  "it dashed beside the measured curve");
  study->add_option("--target-rmse", options.targetRmse,
                    "E1,E2,...: run voltra render --target-rmse's search on the scene for each target, time the "
                    "picked settings and measure them against the reference (study.json: target_picks)");
  addGpuOptions(*study, gpu);
}

int runStudy(const StudyOptions& options, const GpuOptions& gpu) {
  Stopwatch total;
  std::vector<Sweep> sweeps;
  for (const std::string& text : options.sweeps) sweeps.push_back(parseSweep(text));
  if (options.steps && !sweeps.empty())
    fail("--steps sets the default design's steps; with --sweep, sweep step=... instead");
  std::vector<std::string> steps = defaultSteps();
  if (options.steps) {
    steps = parseSweep("step=" + *options.steps).values;
  }
  const std::vector<plot::ChartPoint> targets = parseTargets(options.targets);
  const PlotMetric metric = options.plotMetric == "rmse" ? PlotMetric::kRmse : PlotMetric::kRmseRgb;

  const fs::path base = options.scene ? fs::path(*options.scene).parent_path() : fs::path(".");
  PreparedScene prepared = prepareScene(options.scene, options.overrides);
  const nlohmann::json& document = prepared.document;
  const bool thresholdNamed = !prepared.scene.earlyTerminationAuto;
  Scene baseScene = prepared.scene;
  resolveEarlyTermination(baseScene, kStudyPrecision);
  const std::vector<double> targetRmses =
      options.targetRmse ? parseTargetRmses(*options.targetRmse) : std::vector<double>();
  const Volume& volume = prepared.volume.volume;
  const Design design = sweeps.empty() ? defaultDesign(baseScene, steps) : cartesianDesign(sweeps);
  const std::vector<PlannedConfiguration> planned = planConfigurations(design, document, base, baseScene, volume);
  std::vector<PeerPoint> peers;
  if (options.peers) peers = loadPeers(*options.peers);
  const fs::path folder = prepareOutputFolder(options.output);
  const MachineInfo machine = describeMachine();

  ReferenceOptions referenceOptions;
  referenceOptions.kind = options.reference == "cpu"   ? ReferenceKind::kCpu
                          : options.reference == "gpu" ? ReferenceKind::kGpu
                                                       : defaultReferenceKind(baseScene);
  referenceOptions.step = options.referenceStep;
  referenceOptions.model =
      options.referenceModel == "as-configured" ? ReferenceModel::kAsConfigured : ReferenceModel::kTrilinearPost;
  referenceOptions.directory = folder;

  gpu::Context context({.validation = gpu.validation, .deviceName = gpu.device});
  std::fprintf(stderr, "voltra study: %zu configurations (%s design), %d frames each in %d pass(es), on %s\n",
               planned.size(), design.name.c_str(), options.frames, options.passes,
               context.driverDescription().c_str());
  ReferenceStore references(context, volume, referenceOptions);
  // References first, so that the progress estimate below measures configurations only.
  std::vector<std::string> referenceKeys;
  for (const PlannedConfiguration& p : planned) referenceKeys.push_back(references.referenceFor(p.scene).key);
  // Peers render the scene as given, so they are measured against its reference.
  std::string peerReference;
  if (!peers.empty()) {
    const Reference& baseReference = references.referenceFor(baseScene);
    measurePeers(peers, baseReference);
    peerReference = baseReference.key;
  }

  std::vector<StudyRow> rows = measureRows(planned, referenceKeys, references, context, volume, options);
  if (context.validationLog().count() > 0) {
    fail("Vulkan validation reported ", context.validationLog().count(), " message(s); no results were written");
  }

  markPareto(rows, metric);
  const std::vector<TargetPick> picks = measureTargetPicks(
      targetRmses,
      {.scene = baseScene, .thresholdNamed = thresholdNamed, .frames = options.frames, .passes = options.passes},
      references, context, volume, rows);
  if (context.validationLog().count() > 0) {
    fail("Vulkan validation reported ", context.validationLog().count(), " message(s); no results were written");
  }
  const nlohmann::json referenceRecords = referenceRecordsJson(references);
  MachineInfo machineAtEnd = describeMachine();
  nlohmann::json study = {
      {"command", "voltra study"},
      {"date_utc", utcNow()},
      {"scene_file", options.scene ? *options.scene : "built-in demo"},
      {"overrides", options.overrides},
      {"settings", sceneToJson(baseScene)},
      {"design", design.name},
      {"sweeps", sweepsJson(design)},
      {"frames", options.frames},
      {"passes", options.passes},
      {"timing",
       "per pass, the median of the GPU timestamp times of frames 2..N (frame 1 with one frame); "
       "gpu_ms is the smallest of the passes' medians"},
      {"errors",
       "against the reference on linear premultiplied RGBA in [0,1]: rmse over RGBA, rmse_rgb over RGB, "
       "max_abs over RGBA, psnr = 20 log10(1 / rmse)"},
      {"plot_metric", plotMetricName(metric)},
      {"device", context.driverDescription()},
      {"machine", machineJson(machine)},
      {"load_average_1min_at_end", machineAtEnd.loadAverage1},
      {"reference_options",
       {{"kind", referenceKindName(referenceOptions.kind)},
        {"step", referenceOptions.step},
        {"model", referenceModelName(referenceOptions.model)}}},
      {"references", referenceRecords},
      {"peer_reference", peerReference},
      {"rows", rowsJson(design, rows)},
      {"peers", peersJson(peers)},
      {"error_estimate", options.errorEstimate},
      {"target_picks", targetPicksJson(picks)},
      {"files", {{"csv", "study.csv"}, {"plot", "error_vs_time.png"}}},
  };
  nlohmann::json targetList = nlohmann::json::array();
  for (const auto& t : targets) targetList.push_back({{"ms", t.x}, {"rmse", t.y}});
  study["targets"] = targetList;

  const std::string sceneName = options.scene ? fs::path(*options.scene).stem().string() : "demo";
  const ChartText text{"voltra study: error vs GPU time",
                       sceneSummary(baseScene, sceneName) + "; reference " + referenceKindName(referenceOptions.kind) +
                           " step " + stepText(referenceOptions.step) + "; " + context.deviceName()};
  plot::LogLogChart chart = studyChart(design, rows, peers, metric, targets, text);
  if (!picks.empty()) chart.series.push_back(targetPicksSeries(picks));
  plot::writeLogLogChart(chart, folder / "error_vs_time.png");
  writeTextFile(folder / "study.csv", studyCsv(design, rows));
  study["total_ms"] = total.elapsedMs();
  writeJson(folder / "study.json", study);

  printFront(rows, metric);
  std::printf("wrote %s, %s and %s\n", (folder / "study.csv").c_str(), (folder / "study.json").c_str(),
              (folder / "error_vs_time.png").c_str());
  return 0;
}

}  // namespace voltra::app
