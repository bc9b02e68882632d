// `voltra view [scene.json | VOLUME]`: the windowed viewer on the renderer `voltra render`
// uses, with panels, progressive refinement, scripted input and a frame-time log.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render_command.hpp"

namespace voltra::app {

struct ViewOptions {
  std::optional<std::string> scene;
  std::vector<std::string> overrides;
  std::optional<std::string> script;
  std::optional<std::string> framesLog;
  double budgetMs = 80.0;
  std::optional<double> uiScale;
};

void addViewCommand(CLI::App& app, ViewOptions& options, GpuOptions& gpu);
int runView(const ViewOptions& options, const GpuOptions& gpu);

}  // namespace voltra::app
