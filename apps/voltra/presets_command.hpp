// `voltra presets [--json]`: the transfer-function presets a scene can name, each with its
// description and window, as text or JSON (with the points).
#pragma once

#include <CLI/CLI.hpp>

namespace voltra::app {

struct PresetsOptions {
  bool json = false;
};

void addPresetsCommand(CLI::App& app, PresetsOptions& options);
int runPresets(const PresetsOptions& options);

}  // namespace voltra::app
