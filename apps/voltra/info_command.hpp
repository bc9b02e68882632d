// `voltra info FILE [--json]`: what voltra reads from a volume file (format, dimensions,
// types, geometry, value range, NaN/Inf count, memory, a histogram summary, the default
// window) and how long the load took, as text or JSON.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace voltra::app {

struct InfoOptions {
  std::string file;
  bool json = false;
  std::vector<std::string> overrides;  // volume keys: --set dims=[8,8,8] --set type=uint8
};

void addInfoCommand(CLI::App& app, InfoOptions& options);
int runInfo(const InfoOptions& options);

}  // namespace voltra::app
