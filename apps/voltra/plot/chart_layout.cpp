// Laying out a log-log chart: axis ranges from the data, text measured with the fonts the
// drawing uses, the legend's rows, and the figure's height.
#include "plot/chart_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "plot/cairo_handle.hpp"
#include "plot/chart_text.hpp"

namespace voltra::plot {
namespace {

// Margins, in pixels. The left one holds the y-axis label and tick labels like 10^-3; the
// bottom one the x tick labels and the x-axis label.
constexpr double kPlotLeft = 100.0;
constexpr double kPlotBottomMargin = 70.0;
constexpr double kMinPlotHeight = 120.0;
constexpr double kRightMargin = 12.0;
constexpr double kLegendWidth = 380.0;      // or 30% of a narrower figure
constexpr double kLegendGap = 28.0;         // between the frame and the legend
constexpr double kLegendTextIndent = 48.0;  // the sample of line and marker goes before
constexpr double kLegendRowGap = 8.0;
constexpr double kTitleBaseline = 30.0;
constexpr double kSubtitleBaseline = 56.0;
constexpr double kBodyAscent = 14.0;  // of the 15-pixel body face, rounded up

}  // namespace

ChartAxes chartAxes(const LogLogChart& chart) {
  double xLo = std::numeric_limits<double>::infinity(), xHi = 0.0;
  double yLo = std::numeric_limits<double>::infinity(), yHi = 0.0;
  auto include = [&](const std::vector<ChartPoint>& points) {
    for (const ChartPoint& p : points) {
      if (!plottable(p)) continue;
      xLo = std::min(xLo, p.x), xHi = std::max(xHi, p.x);
      yLo = std::min(yLo, p.y), yHi = std::max(yHi, p.y);
    }
  };
  for (const ChartSeries& series : chart.series) include(series.points);
  include(chart.front);
  include(chart.targets);
  if (!(xHi > 0.0)) return {LogAxis{0, 1}, LogAxis{0, 1}};
  return {LogAxis::enclosing(xLo, xHi), LogAxis::enclosing(yLo, yHi)};
}

Point ChartLayout::at(ChartPoint p) const {
  return {plot.x0 + axes.x.fraction(p.x) * (plot.x1 - plot.x0), plot.y1 - axes.y.fraction(p.y) * (plot.y1 - plot.y0)};
}

ChartLayout layOutChart(const LogLogChart& chart) {
  if (chart.width < kMinChartWidth || chart.height < kMinChartHeight) {
    fail("chart size ", chart.width, "x", chart.height, " is below the smallest that fits its parts, ", kMinChartWidth,
         "x", kMinChartHeight);
  }
  // Text is measured on a scratch surface with the faces the drawing uses.
  const CairoSurface scratch = createImageSurface(1, 1, "measuring the chart's text");
  const CairoContext cr = createContext(scratch.get(), "measuring the chart's text");
  useFont(cr.get(), TextRole::kBody);

  ChartLayout layout;
  layout.width = chart.width;
  layout.lineHeight = kBodyLineHeight;
  layout.titleOrigin = {kPlotLeft, kTitleBaseline};
  layout.subtitleOrigin = {kPlotLeft, kSubtitleBaseline};
  layout.subtitleLines = wrapText(cr.get(), chart.subtitle, chart.width - kPlotLeft - kRightMargin);
  const double top = layout.subtitleLines.empty()
                         ? kSubtitleBaseline - kBodyAscent
                         : kSubtitleBaseline + double(layout.subtitleLines.size() - 1) * kBodyLineHeight + 24.0;

  const double legendWidth = std::min(kLegendWidth, 0.3 * chart.width);
  layout.legend = {chart.width - kRightMargin - legendWidth, top, chart.width - kRightMargin, top};
  auto addRow = [&](LegendSample sample, std::size_t series, const std::string& label) {
    LegendRow row;
    row.sample = sample;
    row.series = series;
    row.lines = wrapText(cr.get(), label, legendWidth - kLegendTextIndent);
    const double y = layout.legend.y1;
    row.sampleCentre = {layout.legend.x0 + 20.0, y + 9.0};
    row.textOrigin = {layout.legend.x0 + kLegendTextIndent, y + kBodyAscent};
    row.bottom = y + double(std::max<std::size_t>(row.lines.size(), 1)) * kBodyLineHeight;
    layout.legend.y1 = row.bottom + kLegendRowGap;
    layout.legendRows.push_back(std::move(row));
  };
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    if (!chart.series[i].label.empty()) addRow(LegendSample::kSeries, i, chart.series[i].label);
  }
  if (!chart.front.empty() && !chart.frontLabel.empty()) addRow(LegendSample::kFront, 0, chart.frontLabel);
  if (!chart.targets.empty() && !chart.targetLabel.empty()) addRow(LegendSample::kTargets, 0, chart.targetLabel);

  // A long legend or subtitle makes the figure taller rather than running off its bottom
  // or squeezing the plot.
  const double needed = std::max(layout.legend.y1 + kRightMargin, top + kMinPlotHeight + kPlotBottomMargin);
  layout.height = std::max(chart.height, int(std::ceil(needed)));
  layout.plot = {kPlotLeft, top, layout.legend.x0 - kLegendGap, layout.height - kPlotBottomMargin};
  layout.axes = chartAxes(chart);
  // cairo's errors are sticky: a failed measurement anywhere above shows here.
  checkCairo(cairo_status(cr.get()), "measuring the chart's text");
  return layout;
}

}  // namespace voltra::plot
