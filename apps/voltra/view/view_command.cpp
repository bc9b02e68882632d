#include "view/view_command.hpp"

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "gpu/context.hpp"
#include "scene/output_precision.hpp"
#include "scene_setup.hpp"
#include "view/script.hpp"
#include "view/viewer.hpp"
#include "view/window.hpp"

namespace voltra::app {
namespace {

void checkOutputFolder(const std::filesystem::path& path, const char* option) {
  const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    fail(option, " '", path.string(), "': folder '", parent.string(), "' does not exist");
}

}  // namespace

void addViewCommand(CLI::App& app, ViewOptions& options, GpuOptions& gpu) {
  CLI::App* view = app.add_subcommand("view", "show a scene (default: the built-in demo) in a window");
  view->add_option("scene", options.scene,
                   "scene file (*.json), or a volume file or folder to show with default settings; none: the demo");
  view->add_option("--set", options.overrides, "override a scene key, e.g. --set image.width=768")->take_all();
  view->add_option("--script", options.script, "replay the input of an events file (docs/viewer.md), then close");
  view->add_option("--frames-log", options.framesLog, "write every frame's times to this JSON file on closing");
  view->add_option("--budget-ms", options.budgetMs, "render time per frame while the camera moves")
      ->check(CLI::Range(0.01, 10000.0));
  view->add_option("--ui-scale", options.uiScale,
                   "scale of the panels and their text (default: the monitor's content scale)")
      ->check(CLI::Range(0.5, 4.0));
  addGpuOptions(*view, gpu);
}

int runView(const ViewOptions& options, const GpuOptions& gpu) {
  view::requireDisplay();  // before the volume loads: no display is one line at once
  std::vector<view::ScriptEvent> events;
  if (options.script) events = view::loadScript(*options.script);
  if (options.framesLog) checkOutputFolder(*options.framesLog, "--frames-log");
  PreparedScene prepared = prepareScene(options.scene, options.overrides);
  Scene scene = prepared.scene;
  if (scene.histogramImage()) {
    fail("render_mode \"", nameOf(scene.renderMode),
         "\" is a chart of the histogram, which voltra render writes; voltra view shows a rendering");
  }
  // The window shows 8-bit values: "auto" early termination takes a PNG's threshold, which
  // a saved scene then names, so `voltra render` of it draws the same image.
  resolveEarlyTermination(scene, OutputPrecision::kEightBit);
  view::Window window(scene.image.width, scene.image.height,
                      "voltra view: " + (options.scene ? *options.scene : std::string("demo")));
  gpu::Context context({.validation = gpu.validation,
                        .deviceName = gpu.device,
                        .surfaceExtensions = window.vulkanExtensions(),
                        .createSurface = [&window](VkInstance instance) { return window.createSurface(instance); }});
  {
    view::Viewer viewer(context, window, prepared.volume.volume, scene,
                        {.budgetMs = options.budgetMs,
                         .script = std::move(events),
                         .framesLog = options.framesLog,
                         .uiScale = options.uiScale});
    viewer.run();
  }
  if (context.validationLog().count() > 0) {
    std::string first = context.validationLog().messages().front();
    std::replace(first.begin(), first.end(), '\n', ' ');
    fail("Vulkan validation reported ", context.validationLog().count(), " message(s), the first: ", first);
  }
  return 0;
}

}  // namespace voltra::app
