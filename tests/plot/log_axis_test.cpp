// Log axes: whole decades around the data, positions along them, the range a chart's
// plottable points need and the points it leaves out.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "plot/chart_layout.hpp"
#include "plot/log_axis.hpp"

namespace voltra::plot {
namespace {

bool covers(const LogAxis& axis, double value) {
  return std::pow(10.0, axis.minExponent) <= value && value <= std::pow(10.0, axis.maxExponent);
}

TEST(LogAxis, SpansWholeDecadesAroundTheData) {
  const LogAxis a = LogAxis::enclosing(3.2, 740.0);
  EXPECT_EQ(a.minExponent, 0);
  EXPECT_EQ(a.maxExponent, 3);
  EXPECT_NEAR(a.fraction(10.0), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.fraction(1.0), 0.0, 1e-12);
  EXPECT_NEAR(a.fraction(1000.0), 1.0, 1e-12);
  const LogAxis b = LogAxis::enclosing(2e-4, 3e-4);
  EXPECT_EQ(b.minExponent, -4);
  EXPECT_EQ(b.maxExponent, -3);
  const LogAxis c = LogAxis::enclosing(5.0, 5.0);  // one point: still a decade
  EXPECT_EQ(c.maxExponent - c.minExponent, 1);
  // A point on a decade gets a little room rather than sitting on the frame.
  const LogAxis d = LogAxis::enclosing(10.0, 100.0);
  EXPECT_EQ(d.minExponent, 0);
  EXPECT_EQ(d.maxExponent, 3);
}

TEST(LogAxis, ExponentsUseATypographicMinus) {
  EXPECT_EQ(exponentText(-3), "\u22123");
  EXPECT_EQ(exponentText(0), "0");
  EXPECT_EQ(exponentText(12), "12");
}

TEST(ChartAxes, CoverEveryPlottablePoint) {
  LogLogChart chart;
  chart.series.push_back({"a", {{0.37, 4.2e-5}, {2.0, 0.3}}, seriesColor(0)});
  chart.series.push_back({"b", {{950.0, 2e-3}}, seriesColor(1)});
  chart.front = {{0.37, 4.2e-5}};
  chart.targets = {{1500.0, 1e-6}};  // the targets widen the range too
  const ChartAxes axes = chartAxes(chart);
  for (const ChartPoint p : {ChartPoint{0.37, 4.2e-5}, {2.0, 0.3}, {950.0, 2e-3}, {1500.0, 1e-6}}) {
    EXPECT_TRUE(covers(axes.x, p.x)) << p.x;
    EXPECT_TRUE(covers(axes.y, p.y)) << p.y;
  }
  EXPECT_EQ(axes.x.minExponent, -1);
  EXPECT_EQ(axes.x.maxExponent, 4);
  EXPECT_EQ(axes.y.minExponent, -7);  // 1e-6 sits on a decade: the padding adds one
  EXPECT_EQ(axes.y.maxExponent, 0);
}

TEST(ChartAxes, LeaveOutPointsLogAxesCannotShow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  LogLogChart chart;
  chart.series.push_back({"a", {{2.0, 3e-3}, {20.0, 4e-2}}, seriesColor(0)});
  const ChartAxes clean = chartAxes(chart);
  for (const ChartPoint bad : {ChartPoint{0.0, 1e-3},
                               {-5.0, 1e-3},
                               {3.0, 0.0},
                               {3.0, -1.0},
                               {nan, 1e-3},
                               {3.0, nan},
                               {inf, 1e-3},
                               {3.0, inf},
                               {1e-300, -0.0}}) {
    EXPECT_FALSE(plottable(bad));
    chart.series[0].points.push_back(bad);
    chart.front.push_back(bad);
    chart.targets.push_back(bad);
  }
  const ChartAxes axes = chartAxes(chart);
  EXPECT_EQ(axes.x.minExponent, clean.x.minExponent);
  EXPECT_EQ(axes.x.maxExponent, clean.x.maxExponent);
  EXPECT_EQ(axes.y.minExponent, clean.y.minExponent);
  EXPECT_EQ(axes.y.maxExponent, clean.y.maxExponent);
  EXPECT_TRUE(plottable({2.0, 3e-3}));

  // Nothing plottable: one decade on both axes.
  LogLogChart empty;
  empty.series.push_back({"nothing", {{0.0, 0.0}, {nan, 1.0}}, seriesColor(0)});
  const ChartAxes none = chartAxes(empty);
  EXPECT_EQ(none.x.minExponent, 0);
  EXPECT_EQ(none.x.maxExponent, 1);
  EXPECT_EQ(none.y.minExponent, 0);
  EXPECT_EQ(none.y.maxExponent, 1);
}

}  // namespace
}  // namespace voltra::plot
