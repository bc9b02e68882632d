// `voltra bench`: the benchmark workload of ../shared/bench/workload.md (256^3 uint8
// blobs in a shell, 512x512, orthographic, azimuth 30 elevation 20) across blend modes,
// shading, empty-space skipping and steps; prints a table and writes JSON.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "render_command.hpp"

namespace voltra::app {

struct BenchOptions {
  std::optional<std::string> volume;  // vol256.raw from make_volume.py; default: generated blobs
  std::optional<std::string> output;
  int frames = 6;
  bool quick = false;  // one configuration per mode, for smoke tests
};

void addBenchCommand(CLI::App& app, BenchOptions& options, GpuOptions& gpu);
int runBench(const BenchOptions& options, const GpuOptions& gpu);

}  // namespace voltra::app
