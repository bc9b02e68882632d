// Laying out and drawing a histogram chart: cairo for the frame, ticks and text; the plot's
// pixels written directly, bin by bin.
#include "plot/histogram_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "plot/cairo_handle.hpp"
#include "plot/chart_text.hpp"
#include "plot/marks.hpp"

namespace voltra::plot {
namespace {

constexpr double kTickLength = 5.0;

void strokeLine(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_new_path(cr);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

// Frame, ticks, tick labels, axis labels and title, around (never inside) the plot.
void drawDecorations(cairo_t* cr, const HistogramChart& chart, const HistogramLayout& layout) {
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  setColor(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  // A 1-pixel frame on the pixels just outside the plot.
  const double x0 = layout.plotX - 0.5, y0 = layout.plotY - 0.5;
  const double x1 = layout.plotX + layout.plotWidth + 0.5, y1 = layout.plotBottom() + 0.5;
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);

  useFont(cr, TextRole::kTick);
  for (const AxisTick& tick : chart.xTicks) {
    const double x = std::floor(layout.plotX + std::clamp(tick.fraction, 0.0, 1.0) * layout.plotWidth) + 0.5;
    strokeLine(cr, x, y1, x, y1 + kTickLength);
    showText(cr, x - 0.5 * textWidth(cr, tick.label), y1 + kTickLength + 16.0, tick.label);
  }
  for (const AxisTick& tick : chart.yTicks) {
    const double y = std::floor(layout.plotBottom() - std::clamp(tick.fraction, 0.0, 1.0) * layout.plotHeight) + 0.5;
    strokeLine(cr, x0 - kTickLength, y, x0, y);
    showText(cr, x0 - kTickLength - 3.0 - textWidth(cr, tick.label), y + 5.0, tick.label);
  }
  useFont(cr, TextRole::kBody);
  showText(cr, layout.plotX + 0.5 * layout.plotWidth - 0.5 * textWidth(cr, chart.xLabel), y1 + 48.0, chart.xLabel);
  showText(cr, 12.0, layout.plotY - 14.0, chart.title);
  // The y label reads bottom to top: a quarter turn counter-clockwise about its baseline.
  cairo_save(cr);
  cairo_translate(cr, 20.0, layout.plotY + 0.5 * layout.plotHeight);
  cairo_rotate(cr, -0.5 * M_PI);
  showText(cr, -0.5 * textWidth(cr, chart.yLabel), 0.0, chart.yLabel);
  cairo_restore(cr);
}

void fill(std::vector<float>& rgba, int width, int x0, int y0, int x1, int y1, Color c) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      float* p = &rgba[(std::size_t(y) * width + x) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
    }
  }
}

}  // namespace

int HistogramLayout::barPixels(double h, bool occupied) const {
  if (!occupied) return 0;
  return std::clamp(int(std::lround(h * plotHeight)), 1, plotHeight);
}

HistogramLayout layOutHistogram(const HistogramChart& chart) {
  if (chart.columns < 1 || chart.rows < 1) fail("histogram chart: ", chart.columns, "x", chart.rows, " bins");
  const std::size_t bins = std::size_t(chart.columns) * chart.rows;
  if (chart.occupied.size() != bins || chart.colours.size() != bins ||
      (chart.rows == 1 && chart.barHeights.size() != bins))
    fail("histogram chart: per-bin data does not match ", chart.columns, "x", chart.rows, " bins");
  HistogramLayout layout;
  layout.width = chart.width;
  layout.height = chart.height;
  const int across = chart.width - kHistogramMarginLeft - kHistogramMarginRight;
  const int up = chart.height - kHistogramMarginTop - kHistogramMarginBottom;
  if (across < chart.columns) {
    fail("a histogram of ", chart.columns, " bins across (", chart.columnsKey, ") needs an image at least ",
         chart.columns + kHistogramMarginLeft + kHistogramMarginRight, " pixels wide (image.width is ", chart.width,
         ")");
  }
  const int minUp = chart.rows > 1 ? chart.rows : kMinBarPlotHeight;
  if (up < minUp) {
    fail("a histogram ", chart.rows > 1 ? concat("of ", chart.rows, " bins up (", chart.rowsKey, ") ") : "",
         "needs an image at least ", minUp + kHistogramMarginTop + kHistogramMarginBottom,
         " pixels high (image.height is ", chart.height, ")");
  }
  layout.columns = chart.columns;
  layout.rows = chart.rows;
  layout.plotX = kHistogramMarginLeft;
  layout.plotY = kHistogramMarginTop;
  layout.plotWidth = across;
  layout.plotHeight = up;
  return layout;
}

std::vector<float> drawHistogramChart(const HistogramChart& chart, const HistogramLayout& layout) {
  CairoSurface surface = createImageSurface(layout.width, layout.height, "histogram chart");
  {
    CairoContext context = createContext(surface.get(), "histogram chart");
    drawDecorations(context.get(), chart, layout);
    checkCairo(cairo_status(context.get()), "histogram chart");
  }
  cairo_surface_flush(surface.get());
  // ARGB32 is premultiplied, one native-endian 32-bit word per pixel; the chart is opaque.
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  std::vector<float> rgba(std::size_t(layout.width) * layout.height * 4);
  for (int y = 0; y < layout.height; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + std::size_t(y) * stride);
    for (int x = 0; x < layout.width; ++x) {
      const uint32_t p = row[x];
      float* out = &rgba[(std::size_t(y) * layout.width + x) * 4];
      out[0] = float((p >> 16) & 0xFF) / 255.0f;
      out[1] = float((p >> 8) & 0xFF) / 255.0f;
      out[2] = float(p & 0xFF) / 255.0f;
      out[3] = float(p >> 24) / 255.0f;
    }
  }
  const int w = layout.width;
  fill(rgba, w, layout.plotX, layout.plotY, layout.plotX + layout.plotWidth, layout.plotBottom(), {0, 0, 0, 1});
  for (int r = 0; r < chart.rows; ++r) {
    for (int c = 0; c < chart.columns; ++c) {
      const std::size_t bin = std::size_t(r) * chart.columns + c;
      if (!chart.occupied[bin]) continue;
      const int x0 = layout.binLeft(c), x1 = layout.binLeft(c + 1);
      if (chart.rows > 1) {
        fill(rgba, w, x0, layout.binTop(r), x1, layout.binTop(r - 1), chart.colours[bin]);
      } else {
        const int bar = layout.barPixels(chart.barHeights[bin], true);
        fill(rgba, w, x0, layout.plotBottom() - bar, x1, layout.plotBottom(), chart.colours[bin]);
      }
    }
  }
  return rgba;
}

}  // namespace voltra::plot
