// voltra: command-line entry. Every error ends here as one line on stderr and exit 1.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "info_command.hpp"
#include "presets_command.hpp"
#include "render_command.hpp"
#include "study_command.hpp"

int main(int argc, char** argv) {
  using namespace voltra;
  CLI::App app{"voltra: volume rendering on Vulkan compute"};
  app.require_subcommand(1);
  app.fallthrough();  // -v works after the subcommand too
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity, "print progress (-vv: details)")->configurable(false);
  app::GpuOptions gpu;
  app::RenderOptions render;
  app::addRenderCommand(app, render, gpu);
  app::BenchOptions bench;
  app::addBenchCommand(app, bench, gpu);
  app::InfoOptions info;
  app::addInfoCommand(app, info);
  app::PresetsOptions presets;
  app::addPresetsCommand(app, presets);
  app::StudyOptions study;
  app::addStudyCommand(app, study, gpu);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  if (verbosity > 0) log::setLevel(verbosity > 1 ? log::Level::kDebug : log::Level::kInfo);
  try {
    if (app.got_subcommand("render")) return app::runRender(render, gpu);
    if (app.got_subcommand("bench")) return app::runBench(bench, gpu);
    if (app.got_subcommand("info")) return app::runInfo(info);
    if (app.got_subcommand("presets")) return app::runPresets(presets);
    if (app.got_subcommand("study")) return app::runStudy(study, gpu);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "voltra: error: %s\n", error.what());
    return 1;
  }
  return 1;
}
