// `voltra study --target-rmse`: what `voltra render --target-rmse` picks on the study's
// scene for each target, timed like a row from a fresh renderer at the picked settings and
// measured against the same reference, beside the cheapest rows of the study whose
// measured error meets the target.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/context.hpp"
#include "plot/log_chart.hpp"
#include "scene/scene.hpp"
#include "study/image_error.hpp"
#include "study/reference.hpp"
#include "study/results.hpp"
#include "volume/volume.hpp"

namespace voltra::app {

struct TargetPick {
  double target = 0.0;
  bool met = false;  // the estimate met the target
  double step = 0.0;
  std::optional<double> earlyTermination;
  double estimateRmse = 0.0;
  ImageError error;  // of the picked settings' image against the reference
  std::vector<double> passMediansMs;
  double gpuMs = 0.0;  // the smallest pass median, as for rows
  std::uint64_t samples = 0;
  double searchMs = 0.0;
  std::size_t trials = 0;
  std::string referenceKey;
  // Rows whose measured RMSE (RGB) meets the target: the fastest and the one of fewest samples.
  std::optional<std::size_t> fastestRow;
  std::optional<std::size_t> fewestSamplesRow;
};

struct TargetPickInputs {
  const Scene& scene;   // the study's scene, defaults resolved, its early termination resolved
  bool thresholdNamed;  // the scene file named early_termination: the search keeps it
  int frames = 5;
  int passes = 1;
};

std::vector<TargetPick> measureTargetPicks(const std::vector<double>& targets, const TargetPickInputs& inputs,
                                           ReferenceStore& references, gpu::Context& context, const Volume& volume,
                                           const std::vector<StudyRow>& rows);

nlohmann::json targetPicksJson(const std::vector<TargetPick>& picks);

// The picks as one unconnected series at (GPU ms, achieved RMSE on RGB).
plot::ChartSeries targetPicksSeries(const std::vector<TargetPick>& picks);

// "0.001,3e-4" -> targets, each > 0; throws voltra::Error naming the bad one.
std::vector<double> parseTargetRmses(const std::string& text);

}  // namespace voltra::app
