// `voltra study`: error against a converged reference versus GPU time, over sweeps of
// scene settings, written as study.csv, study.json and error_vs_time.png.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render_command.hpp"

namespace voltra::app {

struct StudyOptions {
  std::optional<std::string> scene;
  std::vector<std::string> overrides;
  std::vector<std::string> sweeps;
  std::optional<std::string> steps;
  std::string output;
  int frames = 5;
  int passes = 1;
  std::string reference = "auto";
  double referenceStep = 1.0 / 32.0;
  std::string referenceModel = "trilinear-post";
  std::optional<std::string> peers;
  std::string plotMetric = "rmse_rgb";
  std::vector<std::string> targets;
  bool errorEstimate = false;
  std::optional<std::string> targetRmse;
};

void addStudyCommand(CLI::App& app, StudyOptions& options, GpuOptions& gpu);
int runStudy(const StudyOptions& options, const GpuOptions& gpu);

}  // namespace voltra::app
