// The chart's layout: the legend lists every labelled series, the front and the targets
// in order, its rows fit the panel without overlapping, the figure grows for a long
// legend, and data positions follow the log axes.
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plot/chart_layout.hpp"
#include "sample_charts.hpp"

namespace voltra::plot {
namespace {

std::string joinedLines(const LegendRow& row) {
  std::string text;
  for (const std::string& line : row.lines) text += (text.empty() ? "" : " ") + line;
  return text;
}

TEST(ChartLayout, LegendListsEverySeriesThenTheFrontAndTheTargets) {
  LogLogChart chart = sampleChart();
  chart.series.push_back({"", {{2.0, 1e-2}}, seriesColor(5)});  // unlabelled: not listed
  const ChartLayout layout = layOutChart(chart);
  ASSERT_EQ(layout.legendRows.size(), 5u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(layout.legendRows[i].sample, LegendSample::kSeries);
    EXPECT_EQ(layout.legendRows[i].series, i);
    EXPECT_EQ(joinedLines(layout.legendRows[i]), chart.series[i].label);
  }
  EXPECT_EQ(layout.legendRows[3].sample, LegendSample::kFront);
  EXPECT_EQ(joinedLines(layout.legendRows[3]), "front");
  EXPECT_EQ(layout.legendRows[4].sample, LegendSample::kTargets);
  EXPECT_EQ(joinedLines(layout.legendRows[4]), "targets");

  // Without a front or targets (or their labels) there is no row for them.
  chart.front.clear();
  chart.targetLabel.clear();
  EXPECT_EQ(layOutChart(chart).legendRows.size(), 3u);
}

TEST(ChartLayout, LegendRowsStackInsideThePanelBesideThePlot) {
  LogLogChart chart = sampleChart();
  chart.series[1].label = "a label long enough that it has to wrap onto more than one line of the legend";
  const ChartLayout layout = layOutChart(chart);
  EXPECT_GT(layout.legendRows[1].lines.size(), 1u);
  EXPECT_EQ(joinedLines(layout.legendRows[1]), chart.series[1].label);
  EXPECT_LT(layout.plot.x1, layout.legend.x0);
  EXPECT_LE(layout.legend.x1, layout.width);
  double previousBottom = layout.legend.y0;
  for (const LegendRow& row : layout.legendRows) {
    EXPECT_GE(row.sampleCentre.y, previousBottom);
    EXPECT_GE(row.textOrigin.y, previousBottom);
    EXPECT_TRUE(layout.legend.contains(row.sampleCentre));
    EXPECT_TRUE(layout.legend.contains(row.textOrigin));
    EXPECT_LE(row.bottom, layout.legend.y1);
    previousBottom = row.bottom;
  }
}

TEST(ChartLayout, KeepsTheRequestedSizeAndGrowsTallerForALongLegend) {
  LogLogChart chart = sampleChart();
  const ChartLayout layout = layOutChart(chart);
  EXPECT_EQ(layout.width, 640);
  EXPECT_EQ(layout.height, 400);
  EXPECT_GT(layout.plot.x0, 0.0);
  EXPECT_GT(layout.plot.y0, 0.0);
  EXPECT_LT(layout.plot.y1, layout.height);
  EXPECT_GT(layout.plot.x1 - layout.plot.x0, 100.0);
  EXPECT_GT(layout.plot.y1 - layout.plot.y0, 100.0);

  for (int i = 0; i < 30; ++i) {
    chart.series.push_back({"series " + std::to_string(i), {{3.0, 1e-3}}, seriesColor(std::size_t(i))});
  }
  const ChartLayout tall = layOutChart(chart);
  EXPECT_EQ(tall.width, chart.width);
  EXPECT_GT(tall.height, chart.height);
  EXPECT_LE(tall.legend.y1, tall.height);
  EXPECT_EQ(tall.legendRows.size(), 35u);
}

TEST(ChartLayout, PlacesDecadesOnTheFrame) {
  // Axes [1, 100] x [1e-3, 1e-1]: (10, 1e-2) is mid-plot, the decades are its corners.
  LogLogChart chart = sampleChart();
  chart.series = {{"", {{1.5, 1.5e-3}, {80.0, 8e-2}}, seriesColor(0)}};
  chart.front.clear();
  chart.targets.clear();
  const ChartLayout layout = layOutChart(chart);
  ASSERT_EQ(layout.axes.x.minExponent, 0);
  ASSERT_EQ(layout.axes.x.maxExponent, 2);
  ASSERT_EQ(layout.axes.y.minExponent, -3);
  ASSERT_EQ(layout.axes.y.maxExponent, -1);
  const Point mid = layout.at({10.0, 1e-2});
  EXPECT_NEAR(mid.x, 0.5 * (layout.plot.x0 + layout.plot.x1), 1e-9);
  EXPECT_NEAR(mid.y, 0.5 * (layout.plot.y0 + layout.plot.y1), 1e-9);
  const Point low = layout.at({1.0, 1e-3});
  EXPECT_NEAR(low.x, layout.plot.x0, 1e-9);
  EXPECT_NEAR(low.y, layout.plot.y1, 1e-9);  // y grows upwards
  const Point high = layout.at({100.0, 1e-1});
  EXPECT_NEAR(high.x, layout.plot.x1, 1e-9);
  EXPECT_NEAR(high.y, layout.plot.y0, 1e-9);
}

TEST(ChartLayout, RefusesAFigureTooSmallForItsParts) {
  LogLogChart chart = sampleChart();
  chart.width = kMinChartWidth - 1;
  EXPECT_THROW(layOutChart(chart), Error);
  chart.width = kMinChartWidth;
  chart.height = 0;
  EXPECT_THROW(layOutChart(chart), Error);
  chart.height = kMinChartHeight;
  const ChartLayout smallest = layOutChart(chart);
  EXPECT_GT(smallest.plot.x1 - smallest.plot.x0, 100.0);
}

}  // namespace
}  // namespace voltra::plot
