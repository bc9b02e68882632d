// A study's measured rows and their two tables: study.csv (one row per configuration:
// the swept keys, method, gpu_ms, rmse, rmse_rgb, max_abs, psnr, samples, pareto, and
// estimate_rmse_rgb where the study estimates) and the same rows as JSON for study.json.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/image_error.hpp"
#include "study/sweep.hpp"

namespace voltra::app {

// The renderer's own estimate of a row's error (render/error_estimate.hpp), RGB.
struct RowEstimate {
  double rmse = 0.0;
  double maxAbs = 0.0;
  std::vector<std::pair<std::string, double>> bySource;  // each source's RMSE, in the estimate's order
};

struct StudyRow {
  Configuration configuration;
  std::string method;
  std::vector<double> framesMs;       // every frame's GPU time in the pass that gave gpuMs
  std::vector<double> passMediansMs;  // per pass: the median of its frames without the first
  double gpuMs = 0.0;                 // the smallest pass median: the least disturbed pass
  ImageError error;
  std::uint64_t samples = 0;
  std::size_t bricksTotal = 0;
  std::size_t bricksSkipped = 0;  // bricks empty-space skipping left out entirely
  std::string referenceKey;
  bool pareto = false;
  std::optional<RowEstimate> estimate;  // with --error-estimate
};

// Which error the plot's y axis and the Pareto front use.
enum class PlotMetric { kRmseRgb, kRmse };
std::string plotMetricName(PlotMetric metric);  // the CSV column: "rmse_rgb" or "rmse"
double metricOf(const StudyRow& row, PlotMetric metric);

// Sets `pareto` on the rows of the front of (gpu_ms, metric).
void markPareto(std::vector<StudyRow>& rows, PlotMetric metric);

std::string studyCsv(const Design& design, const std::vector<StudyRow>& rows);
nlohmann::json rowsJson(const Design& design, const std::vector<StudyRow>& rows);

// CSV field quoting (RFC 4180): fields with a comma, quote or line break are quoted.
std::string csvField(const std::string& text);

}  // namespace voltra::app
