#include "render/target_error.hpp"

#include <algorithm>
#include <cmath>
#include <list>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"

namespace voltra::render {
namespace {

constexpr double kThresholds[] = {0.99, 0.999, 0.9999};

double powerOfTwoAtMost(double step) { return std::exp2(std::floor(std::log2(step) + 1e-9)); }

double termRmse(const ErrorEstimate& estimate, std::string_view name) {
  const SourceEstimate* source = estimate.source(name);
  return source ? source->size.rmse : 0.0;
}

struct Trial {
  TargetTrial summary;
  Frame frame;
  ErrorEstimate estimate;
};

}  // namespace

std::optional<double> tighterThreshold(double threshold, double term, double budget) {
  for (double t : kThresholds) {
    if (t > threshold && term * (1.0 - t) / (1.0 - threshold) <= budget) return t;
  }
  return std::nullopt;
}

double looserThreshold(double threshold, double term, double budget) {
  for (double t : kThresholds) {
    if (t < threshold && term * (1.0 - t) / (1.0 - threshold) <= budget) return t;
  }
  return threshold;
}

TargetResult renderToTarget(Renderer& renderer, const CameraSettings& camera, const TargetOptions& options) {
  if (!(options.rmse > 0.0) || !std::isfinite(options.rmse))
    fail("target RMSE ", options.rmse, " must be a positive number");
  Stopwatch time;
  TargetResult result;
  std::list<Trial> trials;
  const auto tried = [&](double step, std::optional<double> threshold) {
    return std::any_of(trials.begin(), trials.end(), [&](const Trial& t) {
      return t.summary.step == step && t.summary.earlyTermination == threshold;
    });
  };
  const auto run = [&](double step, std::optional<double> threshold) -> const Trial& {
    if (renderer.scene().earlyTermination != threshold) renderer.setEarlyTermination(threshold);
    if (renderer.scene().step != step) renderer.setStep(step);
    Trial& trial = trials.emplace_back();
    trial.frame = renderer.render(camera);
    trial.estimate = estimateError(renderer, trial.frame, camera, options.output);
    trial.summary = {.step = step,
                     .earlyTermination = threshold,
                     .estimateRmse = trial.estimate.rmse,
                     .gpuMs = trial.frame.gpuMs,
                     .samples = trial.frame.samples};
    result.searchGpuMs += trial.frame.gpuMs + trial.estimate.extraGpuMs;
    log::info("target ", options.rmse, ": step ", step, ", early termination ",
              threshold ? concat(*threshold) : std::string("off"), ": estimated RMSE ", trial.estimate.rmse, ", ",
              trial.frame.samples, " samples");
    return trial;
  };

  const double target = options.rmse;
  const bool termination = renderer.scene().mode == BlendMode::kComposite && !options.thresholdFixed;
  double step = std::clamp(powerOfTwoAtMost(renderer.scene().step), kFinestTargetStep, kCoarsestTargetStep);
  std::optional<double> threshold = renderer.scene().earlyTermination;
  while (int(trials.size()) < kMaxTargetTrials) {
    const Trial& trial = run(step, threshold);
    const double terminated = termRmse(trial.estimate, "early_termination");
    const double share = kEarlyTerminationShare * target;
    // The output's threshold may be tighter than the target needs: loosened once, from the
    // first trial, where a looser one saves the rays' last voxels.
    if (termination && threshold && trials.size() == 1) {
      const double looser = looserThreshold(*threshold, terminated, share);
      if (looser < *threshold) {
        threshold = looser;
        continue;
      }
    }
    // Termination over its share is cheaper to tighten than the step is to shrink: a tenfold
    // lower term costs the rays that reach the threshold a few voxels more.
    if (termination && threshold && terminated > share) {
      threshold = tighterThreshold(*threshold, terminated, share);
      continue;
    }
    if (trial.estimate.rmse <= target) {
      // Coarser is cheap to try, and the estimate's order 2 may be pessimistic.
      if (2.0 * step > kCoarsestTargetStep || tried(2.0 * step, threshold)) break;
      step *= 2.0;
      continue;
    }
    // Finer: the coarsest step at which the step term, falling as the step squared, fits
    // beside what the other sources leave.
    const double stepTerm = termRmse(trial.estimate, "step");
    const double rest = std::max(0.0, trial.estimate.rmse - stepTerm);
    double next = 0.5 * step;
    while (next * 0.5 >= kFinestTargetStep && rest + stepTerm * std::pow(next / step, 2.0) > target) next *= 0.5;
    if (next < kFinestTargetStep || tried(next, threshold)) break;
    step = next;
  }

  // Between a power of two that meets the target and the one above that does not, the
  // step term's order as observed between the two says where the target is crossed: one
  // trial there (off the powers of two the transfer table is read, so not where the scene
  // asks for the exact function) may save up to half.
  const auto meets = [&](const Trial& t) { return t.estimate.rmse <= target; };
  const Trial* fine = nullptr;
  for (const Trial& t : trials) {
    if (meets(t) && t.summary.earlyTermination == threshold && (!fine || t.summary.step > fine->summary.step))
      fine = &t;
  }
  const Trial* coarse = nullptr;
  for (const Trial& t : trials) {
    if (fine && !meets(t) && t.summary.earlyTermination == threshold && t.summary.step == 2.0 * fine->summary.step)
      coarse = &t;
  }
  const bool anyStep = renderer.scene().transferEvaluation != TransferEvaluation::kExact;
  if (fine && coarse && anyStep && int(trials.size()) < kMaxTargetTrials) {
    const double fineTerm = termRmse(fine->estimate, "step");
    const double coarseTerm = termRmse(coarse->estimate, "step");
    const double budget = target - std::max(0.0, fine->estimate.rmse - fineTerm);
    if (fineTerm > 0.0 && coarseTerm > fineTerm && budget > fineTerm) {
      const double order = std::clamp(std::log2(coarseTerm / fineTerm), 1.0, 4.0);
      const double between = fine->summary.step * std::pow(budget / fineTerm, 1.0 / order) * kTargetStepMargin;
      if (between > kMinTargetStepGain * fine->summary.step && between < 2.0 * fine->summary.step)
        run(between, threshold);
    }
  }

  // The cheapest trial that meets the target, else the most accurate.
  const Trial* best = nullptr;
  for (const Trial& t : trials) {
    result.trials.push_back(t.summary);
    if (!best) {
      best = &t;
    } else if (meets(t) && (!meets(*best) || t.frame.samples < best->frame.samples)) {
      best = &t;
    } else if (!meets(t) && !meets(*best) && t.estimate.rmse < best->estimate.rmse) {
      best = &t;
    }
  }
  result.met = meets(*best);
  if (renderer.scene().earlyTermination != best->summary.earlyTermination)
    renderer.setEarlyTermination(best->summary.earlyTermination);
  if (renderer.scene().step != best->summary.step) renderer.setStep(best->summary.step);
  result.frame = best->frame;
  result.estimate = best->estimate;
  result.searchMs = time.elapsedMs();
  return result;
}

}  // namespace voltra::render
