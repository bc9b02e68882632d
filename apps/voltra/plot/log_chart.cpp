// A log-log chart from description to PNG file: layout, drawing, every cairo status checked.
#include "plot/log_chart.hpp"

#include <cmath>
#include <iterator>

#include "core/error.hpp"
#include "plot/cairo_handle.hpp"
#include "plot/chart_drawing.hpp"
#include "plot/chart_layout.hpp"
#include "plot/png_file.hpp"

namespace voltra::plot {

bool plottable(ChartPoint p) { return std::isfinite(p.x) && std::isfinite(p.y) && p.x > 0.0 && p.y > 0.0; }

Color seriesColor(std::size_t index) {
  // Ten colours that stay apart for common colour-vision deficiencies (after Okabe-Ito,
  // extended with darker tones).
  static constexpr Color kPalette[] = {
      {0.00f, 0.45f, 0.70f, 1.0f}, {0.90f, 0.38f, 0.00f, 1.0f}, {0.00f, 0.62f, 0.45f, 1.0f},
      {0.80f, 0.47f, 0.65f, 1.0f}, {0.34f, 0.71f, 0.91f, 1.0f}, {0.84f, 0.15f, 0.16f, 1.0f},
      {0.55f, 0.42f, 0.10f, 1.0f}, {0.40f, 0.20f, 0.60f, 1.0f}, {0.45f, 0.45f, 0.45f, 1.0f},
      {0.75f, 0.70f, 0.00f, 1.0f},
  };
  return kPalette[index % std::size(kPalette)];
}

void writeLogLogChart(const LogLogChart& chart, const std::filesystem::path& path) {
  const std::string what = concat("chart '", path.string(), "'");
  ChartLayout layout;
  try {
    layout = layOutChart(chart);
  } catch (const Error& error) {
    fail(what, ": ", error.what());
  }
  const CairoSurface surface = createImageSurface(layout.width, layout.height, what);
  {
    const CairoContext cr = createContext(surface.get(), what);
    drawChart(cr.get(), chart, layout);
    // cairo's errors are sticky: a failure anywhere in the drawing shows here.
    checkCairo(cairo_status(cr.get()), what);
  }
  cairo_surface_flush(surface.get());
  checkCairo(cairo_surface_status(surface.get()), what);
  writePngFile(surface.get(), path);
}

}  // namespace voltra::plot
