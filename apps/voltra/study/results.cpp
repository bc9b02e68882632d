#include "study/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "study/pareto.hpp"

namespace voltra::app {
namespace {

std::string number(double value, const char* format) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

// JSON has no infinity: an exact match has a PSNR of null.
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

}  // namespace

std::string plotMetricName(PlotMetric metric) { return metric == PlotMetric::kRmseRgb ? "rmse_rgb" : "rmse"; }

double metricOf(const StudyRow& row, PlotMetric metric) {
  return metric == PlotMetric::kRmseRgb ? row.error.rmseRgb : row.error.rmse;
}

void markPareto(std::vector<StudyRow>& rows, PlotMetric metric) {
  std::vector<Cost> costs;
  for (const StudyRow& row : rows) costs.push_back({row.gpuMs, metricOf(row, metric)});
  for (StudyRow& row : rows) row.pareto = false;
  for (std::size_t i : paretoFront(costs)) rows[i].pareto = true;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string studyCsv(const Design& design, const std::vector<StudyRow>& rows) {
  const bool estimates = std::any_of(rows.begin(), rows.end(), [](const StudyRow& row) { return row.estimate; });
  std::string csv;
  for (const std::string& key : design.keys) csv += csvField(key) + ",";
  csv += std::string("method,gpu_ms,rmse,rmse_rgb,max_abs,psnr,samples,pareto") +
         (estimates ? ",estimate_rmse_rgb" : "") + "\n";
  for (const StudyRow& row : rows) {
    for (const std::string& key : design.keys) {
      const std::string* value = row.configuration.find(key);
      csv += (value ? csvField(*value) : std::string()) + ",";
    }
    csv += csvField(row.method) + "," + number(row.gpuMs, "%.4f") + "," + number(row.error.rmse, "%.6e") + "," +
           number(row.error.rmseRgb, "%.6e") + "," + number(row.error.maxAbs, "%.6e") + "," +
           number(row.error.psnr, "%.4f") + "," + std::to_string(row.samples) + "," + (row.pareto ? "true" : "false");
    if (estimates) csv += ",";
    if (row.estimate) csv += number(row.estimate->rmse, "%.6e");
    csv += "\n";
  }
  return csv;
}

nlohmann::json rowsJson(const Design& design, const std::vector<StudyRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const StudyRow& row : rows) {
    nlohmann::json entry;
    for (const std::string& key : design.keys) {
      for (const Assignment& assignment : row.configuration.assignments) {
        if (assignment.key == key) entry[key] = assignmentValue(assignment);
      }
    }
    entry["method"] = row.method;
    entry["gpu_ms"] = row.gpuMs;
    entry["frames_gpu_ms"] = row.framesMs;
    entry["pass_median_gpu_ms"] = row.passMediansMs;
    entry["rmse"] = row.error.rmse;
    entry["rmse_rgb"] = row.error.rmseRgb;
    entry["max_abs"] = row.error.maxAbs;
    entry["psnr"] = finiteOrNull(row.error.psnr);
    entry["samples"] = row.samples;
    entry["bricks_total"] = row.bricksTotal;
    entry["bricks_skipped"] = row.bricksSkipped;
    entry["pareto"] = row.pareto;
    entry["reference"] = row.referenceKey;
    if (row.estimate) {
      nlohmann::json sources = nlohmann::json::object();
      for (const auto& [name, rmse] : row.estimate->bySource) sources[name] = rmse;
      entry["error_estimate"] = {
          {"rmse_rgb", row.estimate->rmse}, {"max_abs", row.estimate->maxAbs}, {"by_source_rmse_rgb", sources}};
    }
    out.push_back(entry);
  }
  return out;
}

}  // namespace voltra::app
