// `voltra animate`: the frames of a scene's transition (docs/transitions.md) at evenly
// spaced steps t = k / 2^24, written as an MP4 or numbered images, with a per-frame report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render_command.hpp"

namespace voltra::app {

struct AnimateOptions {
  std::optional<std::string> scene;
  std::vector<std::string> overrides;
  std::string output;
  std::optional<std::string> report;
  int64_t frames = 0;
  double fps = 30.0;
  double from = 0.0;
  double to = 1.0;
};

void addAnimateCommand(CLI::App& app, AnimateOptions& options, GpuOptions& gpu);
int runAnimate(const AnimateOptions& options, const GpuOptions& gpu);

}  // namespace voltra::app
