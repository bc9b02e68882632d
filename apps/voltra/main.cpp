// voltra: command-line entry. Every error ends here as one line on stderr and exit 1.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "animate_command.hpp"
#include "bench_command.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "info_command.hpp"
#include "presets_command.hpp"
#include "render_command.hpp"
#include "study_command.hpp"
#include "view/view_command.hpp"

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
  app::AnimateOptions animate;
  app::addAnimateCommand(app, animate, gpu);
  app::BenchOptions bench;
  app::addBenchCommand(app, bench, gpu);
  app::InfoOptions info;
  app::addInfoCommand(app, info);
  app::PresetsOptions presets;
  app::addPresetsCommand(app, presets);
  app::StudyOptions study;
  app::addStudyCommand(app, study, gpu);
  app::ViewOptions view;
  app::addViewCommand(app, view, gpu);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help prints the usage and succeeds; any other parse error is a usage error, and
    // like every error it is one line and exit status 1 (not CLI11's text and codes).
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);
    std::string message = error.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    const std::vector<CLI::App*> verbs = app.get_subcommands();
    if (verbs.empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* verb : app.get_subcommands([](CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + verb->get_name();
      message = concat("unknown command '", argv[1], "' (the commands are ", names, ")");
    }
    const std::string help = verbs.empty() ? "voltra --help" : "voltra " + verbs.front()->get_name() + " --help";
    std::fprintf(stderr, "voltra: error: %s (%s lists the options)\n", message.c_str(), help.c_str());
    return 1;
  }
  if (verbosity > 0) log::setLevel(verbosity > 1 ? log::Level::kDebug : log::Level::kInfo);
  try {
    if (app.got_subcommand("render")) return app::runRender(render, gpu);
    if (app.got_subcommand("animate")) return app::runAnimate(animate, gpu);
    if (app.got_subcommand("bench")) return app::runBench(bench, gpu);
    if (app.got_subcommand("info")) return app::runInfo(info);
    if (app.got_subcommand("presets")) return app::runPresets(presets);
    if (app.got_subcommand("study")) return app::runStudy(study, gpu);
    if (app.got_subcommand("view")) return app::runView(view, gpu);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "voltra: error: %s\n", error.what());
    return 1;
  }
  return 1;
}
