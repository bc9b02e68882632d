#include "histogram_command.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "histogram_render.hpp"
#include "io/image_writer.hpp"
#include "report.hpp"
#include "scene/scene_json.hpp"

namespace voltra::app {

int runHistogramRender(const RenderOptions& options, const PreparedScene& prepared, double startMs) {
  Stopwatch time;
  const Scene& scene = prepared.scene;
  const std::string mode = concat("render_mode \"", nameOf(scene.renderMode), "\"");
  if (options.frames > 1) fail("--frames: ", mode, " draws one chart of the histogram, not frames");
  if (options.errorEstimate || options.targetRmse) {
    fail(options.targetRmse ? "--target-rmse" : "--error-estimate", ": ", mode,
         " draws a chart of the histogram; there is no raycast to estimate");
  }
  const HistogramRender chart = renderHistogram(scene, prepared.volume.volume);
  io::writeImage(options.output, chart.layout.width, chart.layout.height, chart.rgba);
  if (options.report) {
    const plot::HistogramLayout& l = chart.layout;
    const nlohmann::json report = {
        {"histogram",
         {{"kind", nameOf(chart.data.kind)},
          {"columns", chart.data.columns},
          {"rows", chart.data.rows},
          {"voxels", chart.data.voxels},
          {"max_count", chart.data.maxCount},
          {"x_range", {chart.data.xRange.x, chart.data.xRange.y}},
          {"y_range", {chart.data.yRange.x, chart.data.yRange.y}},
          {"plot", {{"x", l.plotX}, {"y", l.plotY}, {"width", l.plotWidth}, {"height", l.plotHeight}}}}},
        {"load_ms", prepared.loadMs},
        {"chart_ms", time.elapsedMs()},
        {"total_ms", startMs + time.elapsedMs()},
        {"non_finite_voxels", prepared.volume.nonFiniteVoxels},
        {"settings", sceneToJson(scene)},
    };
    writeJson(*options.report, report);
  }
  log::info("wrote the ", nameOf(chart.data.kind), " chart of ", chart.data.voxels, " voxels to ", options.output);
  return 0;
}

}  // namespace voltra::app
