#include "study/target_picks.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/target_error.hpp"
#include "study/sweep.hpp"

namespace voltra::app {
namespace {

double medianOf(std::vector<double> values) {
  if (values.size() > 1) values.erase(values.begin());  // the first frame, as for rows
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

std::vector<double> parseTargetRmses(const std::string& text) {
  std::vector<double> targets;
  for (const std::string& part : splitTopLevel(text)) {
    double value = 0.0;
    try {
      std::size_t used = 0;
      value = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      fail("--target-rmse '", text, "': '", part, "' is not a number");
    }
    if (!(value > 0.0) || !std::isfinite(value)) fail("--target-rmse '", text, "': '", part, "' must be > 0");
    targets.push_back(value);
  }
  return targets;
}

std::vector<TargetPick> measureTargetPicks(const std::vector<double>& targets, const TargetPickInputs& in,
                                           ReferenceStore& references, gpu::Context& context, const Volume& volume,
                                           const std::vector<StudyRow>& rows) {
  std::vector<TargetPick> picks;
  for (double target : targets) {
    TargetPick pick;
    pick.target = target;
    Scene picked = in.scene;
    {
      render::Renderer searcher(context, in.scene, volume);
      const render::TargetResult result =
          render::renderToTarget(searcher, in.scene.camera, {.rmse = target, .thresholdFixed = in.thresholdNamed});
      pick.met = result.met;
      pick.estimateRmse = result.estimate.rmse;
      pick.searchMs = result.searchMs;
      pick.trials = result.trials.size();
      picked.step = searcher.scene().step;
      picked.earlyTermination = searcher.scene().earlyTermination;
    }
    pick.step = picked.step;
    pick.earlyTermination = picked.earlyTermination;
    // Timed and measured as a row of the study would be: a renderer planned for the pick.
    render::Renderer renderer(context, picked, volume);
    for (int pass = 0; pass < in.passes; ++pass) {
      std::vector<double> framesMs;
      for (int f = 0; f < in.frames; ++f) {
        render::Frame frame = renderer.render();
        framesMs.push_back(frame.gpuMs);
        if (pass == 0 && f == 0) {
          const Reference& reference = references.referenceFor(picked);
          pick.error = compareRgba(frame.rgba, reference.rgba);
          pick.referenceKey = reference.key;
          pick.samples = frame.samples;
        }
      }
      pick.passMediansMs.push_back(medianOf(framesMs));
    }
    pick.gpuMs = *std::min_element(pick.passMediansMs.begin(), pick.passMediansMs.end());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].error.rmseRgb > target) continue;
      if (!pick.fastestRow || rows[i].gpuMs < rows[*pick.fastestRow].gpuMs) pick.fastestRow = i;
      if (!pick.fewestSamplesRow || rows[i].samples < rows[*pick.fewestSamplesRow].samples) pick.fewestSamplesRow = i;
    }
    std::fprintf(stderr,
                 "target RMSE %.3g: step %g, early termination %s: estimated %.3g, measured %.3g (RGB), %.2f ms\n",
                 target, pick.step, pick.earlyTermination ? concat(*pick.earlyTermination).c_str() : "off",
                 pick.estimateRmse, pick.error.rmseRgb, pick.gpuMs);
    picks.push_back(std::move(pick));
  }
  return picks;
}

nlohmann::json targetPicksJson(const std::vector<TargetPick>& picks) {
  nlohmann::json out = nlohmann::json::array();
  for (const TargetPick& p : picks) {
    nlohmann::json entry = {
        {"target_rmse", p.target},
        {"met_by_estimate", p.met},
        {"step", p.step},
        {"early_termination", p.earlyTermination ? nlohmann::json(*p.earlyTermination) : nlohmann::json(false)},
        {"estimate_rmse_rgb", p.estimateRmse},
        {"rmse_rgb", p.error.rmseRgb},
        {"rmse", p.error.rmse},
        {"max_abs", p.error.maxAbs},
        {"gpu_ms", p.gpuMs},
        {"pass_median_gpu_ms", p.passMediansMs},
        {"samples", p.samples},
        {"search_ms", p.searchMs},
        {"trials", p.trials},
        {"reference", p.referenceKey}};
    entry["fastest_row_meeting_target"] = p.fastestRow ? nlohmann::json(*p.fastestRow) : nlohmann::json();
    entry["fewest_samples_row_meeting_target"] =
        p.fewestSamplesRow ? nlohmann::json(*p.fewestSamplesRow) : nlohmann::json();
    out.push_back(entry);
  }
  return out;
}

plot::ChartSeries targetPicksSeries(const std::vector<TargetPick>& picks) {
  plot::ChartSeries series;
  series.label = "--target-rmse picks: measured RMSE at their time";
  series.color = {0.05f, 0.05f, 0.05f, 1.0f};
  series.marker = plot::Marker::kTriangleDown;
  series.connect = false;
  for (const TargetPick& p : picks) series.points.push_back({p.gpuMs, p.error.rmseRgb});
  return series;
}

}  // namespace voltra::app
