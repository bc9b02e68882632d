// `voltra render`: one scene to an image, with an optional JSON report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace voltra::app {

struct GpuOptions {
  std::string device;
  bool validation = false;
};

struct RenderOptions {
  std::optional<std::string> scene;
  std::vector<std::string> overrides;
  std::string output;
  std::optional<std::string> report;
  int frames = 1;
  double orbitDeg = 1.0;
  bool errorEstimate = false;
  std::optional<double> targetRmse;
};

void addGpuOptions(CLI::App& command, GpuOptions& options);
void addRenderCommand(CLI::App& app, RenderOptions& options, GpuOptions& gpu);
int runRender(const RenderOptions& options, const GpuOptions& gpu);

}  // namespace voltra::app
