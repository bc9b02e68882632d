// The log-log chart's drawing order, its data marks and its legend.
#include "plot/chart_drawing.hpp"

#include <span>
#include <vector>

#include "plot/axis_drawing.hpp"
#include "plot/chart_text.hpp"
#include "plot/marks.hpp"

namespace voltra::plot {
namespace {

constexpr double kFrontDash[] = {14.0, 8.0};
constexpr double kLegendFrontDash[] = {9.0, 5.0};  // shorter, so that a dash and a gap fit the sample
constexpr double kSeriesDash[] = {6.0, 4.0};
constexpr double kFrontRingWidth = 2.5;
constexpr double kLegendSampleHalfLength = 18.0;

std::vector<Point> placed(const ChartLayout& layout, const std::vector<ChartPoint>& points) {
  std::vector<Point> out;
  for (const ChartPoint& p : points) {
    if (plottable(p)) out.push_back(layout.at(p));
  }
  return out;
}

std::span<const double> dashOf(const ChartSeries& series) {
  return series.dashed ? std::span<const double>(kSeriesDash) : std::span<const double>();
}

void drawSeries(cairo_t* cr, const ChartLayout& layout, const ChartSeries& series) {
  const std::vector<Point> points = placed(layout, series.points);
  if (series.connect) drawPolyline(cr, points, series.lineWidth, series.color, dashOf(series));
  for (const Point& p : points) drawMarker(cr, series.marker, p, kMarkerRadius, series.color, series.filled);
}

void drawFront(cairo_t* cr, const ChartLayout& layout, const std::vector<ChartPoint>& front) {
  const std::vector<Point> points = placed(layout, front);
  drawPolyline(cr, points, kFrontWidth, kFrontInk, kFrontDash);
  for (const Point& p : points) drawRing(cr, p, kFrontRingRadius, kFrontRingWidth, kFrontInk);
}

void drawLegendSample(cairo_t* cr, const LogLogChart& chart, const LegendRow& row) {
  const Point c = row.sampleCentre;
  const Point stroke[2] = {{c.x - kLegendSampleHalfLength, c.y}, {c.x + kLegendSampleHalfLength, c.y}};
  switch (row.sample) {
    case LegendSample::kSeries: {
      const ChartSeries& series = chart.series[row.series];
      if (series.connect) drawPolyline(cr, stroke, series.lineWidth, series.color, dashOf(series));
      drawMarker(cr, series.marker, c, kMarkerRadius, series.color, series.filled);
      break;
    }
    case LegendSample::kFront:
      drawPolyline(cr, stroke, kFrontWidth, kFrontInk, kLegendFrontDash);
      drawRing(cr, c, kFrontRingRadius, kFrontRingWidth, kFrontInk);
      break;
    case LegendSample::kTargets: drawTargetMark(cr, c); break;
  }
}

void drawLegend(cairo_t* cr, const LogLogChart& chart, const ChartLayout& layout) {
  for (const LegendRow& row : layout.legendRows) {
    drawLegendSample(cr, chart, row);
    useFont(cr, TextRole::kBody);
    setColor(cr, kInk);
    for (std::size_t i = 0; i < row.lines.size(); ++i) {
      showText(cr, row.textOrigin.x, row.textOrigin.y + double(i) * layout.lineHeight, row.lines[i]);
    }
  }
}

void drawHeading(cairo_t* cr, const LogLogChart& chart, const ChartLayout& layout) {
  setColor(cr, kInk);
  useFont(cr, TextRole::kTitle);
  showText(cr, layout.titleOrigin.x, layout.titleOrigin.y, chart.title);
  useFont(cr, TextRole::kBody);
  for (std::size_t i = 0; i < layout.subtitleLines.size(); ++i) {
    showText(cr, layout.subtitleOrigin.x, layout.subtitleOrigin.y + double(i) * layout.lineHeight,
             layout.subtitleLines[i]);
  }
}

}  // namespace

void drawChart(cairo_t* cr, const LogLogChart& chart, const ChartLayout& layout) {
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  drawHeading(cr, chart, layout);

  // Data outside the frame (a marker's edge beside the axis's end) is cut off at it.
  cairo_save(cr);
  const Rect& r = layout.plot;
  cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  cairo_clip(cr);
  drawGrid(cr, layout);
  for (const ChartSeries& series : chart.series) drawSeries(cr, layout, series);
  drawFront(cr, layout, chart.front);
  for (const Point& p : placed(layout, chart.targets)) drawTargetMark(cr, p);
  cairo_restore(cr);

  drawAxes(cr, layout, chart);
  drawLegend(cr, chart, layout);
}

}  // namespace voltra::plot
