// Renders at the cheapest settings whose estimated error (error_estimate.hpp) is at most a
// target RMSE: steps 2^k, then one between the last two; thresholds, where the scene leaves
// early termination to "auto", loosened or tightened tenfold. The cheapest trial wins.
#pragma once

#include <optional>
#include <vector>

#include "render/error_estimate.hpp"
#include "render/renderer.hpp"

namespace voltra::render {

inline constexpr double kCoarsestTargetStep = 4.0;
inline constexpr double kFinestTargetStep = 1.0 / 64.0;
// Early termination may take at most this share of the target; the step gets the rest.
inline constexpr double kEarlyTerminationShare = 0.5;
inline constexpr int kMaxTargetTrials = 12;
// The step between two powers of two is aimed this far short of where the estimate says the
// target is crossed, and tried only where it is at least this many times the one that met it.
inline constexpr double kTargetStepMargin = 0.9;
inline constexpr double kMinTargetStepGain = 1.15;

struct TargetOptions {
  double rmse = 0.0;
  bool thresholdFixed = false;  // the scene named its early termination: it stays
  OutputPrecision output = OutputPrecision::kFloat;
};

struct TargetTrial {
  double step = 0.0;
  std::optional<double> earlyTermination;
  double estimateRmse = 0.0;
  double gpuMs = 0.0;
  uint64_t samples = 0;
};

struct TargetResult {
  Frame frame;             // rendered at the chosen settings (the renderer is left at them)
  ErrorEstimate estimate;  // of that frame
  bool met = false;        // false: no setting tried met the target; the most accurate is kept
  std::vector<TargetTrial> trials;
  double searchMs = 0.0;  // wall time of the whole search, renders and estimates
  double searchGpuMs = 0.0;
};

// Starts from the renderer's step (rounded down to a power of two, within the ladder) and
// threshold; leaves the renderer at the chosen settings.
TargetResult renderToTarget(Renderer& renderer, const CameraSettings& camera, const TargetOptions& options);

// Thresholds of the tenfold ladder (0.99, 0.999, 0.9999), their term predicted from `term` at
// `threshold` by the transmittance left at each, (1 - t') / (1 - t): the first above
// `threshold` whose term is at most `budget`, or off (nullopt) where none is; and the loosest
// at most `threshold` whose term is (`threshold` itself where none looser is).
std::optional<double> tighterThreshold(double threshold, double term, double budget);
double looserThreshold(double threshold, double term, double budget);

}  // namespace voltra::render
