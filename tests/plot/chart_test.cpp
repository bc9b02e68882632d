// The log-log chart: series land where their data says, the front and legend are drawn,
// points that log axes cannot show are left out instead of breaking the range.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "plot/log_chart.hpp"

namespace voltra::plot {
namespace {

bool near(Color a, Color b) { return std::abs(a.r - b.r) < 0.02f && std::abs(a.g - b.g) < 0.02f && std::abs(a.b - b.b) < 0.02f; }

int countColor(const Canvas& canvas, Color color) {
  int n = 0;
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) n += near(canvas.pixel(x, y), color);
  }
  return n;
}

LogLogChart twoSeries() {
  LogLogChart chart;
  chart.title = "title";
  chart.xLabel = "ms";
  chart.yLabel = "RMSE";
  chart.width = 640;
  chart.height = 400;
  chart.series.push_back({"a", {{1.0, 1e-2}, {10.0, 1e-3}}, seriesColor(0), Marker::kCircle, true, true, 2.0});
  chart.series.push_back({"b", {{2.0, 5e-2}, {20.0, 5e-3}}, seriesColor(1), Marker::kSquare, false, true, 2.0});
  chart.front = {{1.0, 1e-2}, {10.0, 1e-3}};
  chart.frontLabel = "front";
  return chart;
}

TEST(LogLogChart, DrawsEverySeriesAndTheFront) {
  const Canvas canvas = drawLogLogChart(twoSeries());
  EXPECT_EQ(canvas.width(), 640);
  EXPECT_EQ(canvas.height(), 400);
  EXPECT_GT(countColor(canvas, seriesColor(0)), 50);
  EXPECT_GT(countColor(canvas, seriesColor(1)), 50);
  EXPECT_GT(countColor(canvas, {0.0f, 0.0f, 0.0f, 1.0f}) + countColor(canvas, {0.25f, 0.25f, 0.25f, 1.0f}), 50);
  for (float v : canvas.rgba()) ASSERT_TRUE(std::isfinite(v));
}

TEST(LogLogChart, PlacesPointsOnDecades) {
  // A single marker at (10, 1e-2) on axes [1, 100] x [1e-3, 1e-1] sits mid-plot.
  LogLogChart chart;
  chart.width = 640;
  chart.height = 400;
  chart.series.push_back({"", {{10.0, 1e-2}}, {1.0f, 0.0f, 0.0f, 1.0f}, Marker::kCircle, true, false, 2.0});
  chart.series.push_back({"", {{1.5, 1.5e-3}, {80.0, 8e-2}}, {0.0f, 0.0f, 1.0f, 1.0f}, Marker::kCircle, true, false, 2.0});
  const Canvas canvas = drawLogLogChart(chart);
  double sx = 0.0, sy = 0.0;
  int n = 0;
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) {
      if (near(canvas.pixel(x, y), {1.0f, 0.0f, 0.0f, 1.0f})) sx += x + 0.5, sy += y + 0.5, ++n;
    }
  }
  ASSERT_GT(n, 20);
  const Rect area = plotArea(chart);
  EXPECT_NEAR(sx / n, 0.5 * (area.x0 + area.x1), 1.0);
  EXPECT_NEAR(sy / n, 0.5 * (area.y0 + area.y1), 1.0);
}

TEST(LogLogChart, LeavesOutPointsLogAxesCannotShow) {
  LogLogChart chart = twoSeries();
  chart.series[0].points.push_back({5.0, 0.0});
  chart.series[0].points.push_back({std::numeric_limits<double>::quiet_NaN(), 1e-3});
  chart.series[0].points.push_back({-1.0, 1e-3});
  const Canvas canvas = drawLogLogChart(chart);
  for (float v : canvas.rgba()) ASSERT_TRUE(std::isfinite(v));
  LogLogChart empty;
  const Canvas blank = drawLogLogChart(empty);  // nothing to plot: axes only, no crash
  EXPECT_EQ(blank.width(), empty.width);
}

TEST(LogLogChart, GrowsTallerForALongLegend) {
  LogLogChart chart = twoSeries();
  for (int i = 0; i < 30; ++i) {
    chart.series.push_back({"a long legend label that wraps onto a second line " + std::to_string(i),
                            {{3.0, 1e-3}}, seriesColor(std::size_t(i)), Marker::kDiamond, true, false, 2.0});
  }
  const Canvas canvas = drawLogLogChart(chart);
  EXPECT_EQ(canvas.width(), chart.width);
  EXPECT_GT(canvas.height(), chart.height);
}

}  // namespace
}  // namespace voltra::plot
