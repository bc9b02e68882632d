// Charts the plot tests draw: two labelled series with a front, targets and a peer-like
// hollow series, at a small size.
#pragma once

#include "plot/log_chart.hpp"

namespace voltra::plot {

inline LogLogChart sampleChart() {
  LogLogChart chart;
  chart.title = "title";
  chart.subtitle = "subtitle";
  chart.xLabel = "ms";
  chart.yLabel = "RMSE";
  chart.width = 640;
  chart.height = 400;
  chart.series.push_back({"a", {{1.5, 2e-2}, {12.0, 2e-3}}, seriesColor(0), Marker::kCircle, true, true, 2.0});
  chart.series.push_back({"b", {{3.0, 5e-2}, {30.0, 5e-3}}, seriesColor(1), Marker::kSquare, true, true, 2.0});
  chart.series.push_back({"peer", {{60.0, 4e-3}}, {0.5f, 0.1f, 0.4f, 1.0f}, Marker::kDiamond, false, true, 1.5});
  chart.front = {{1.5, 2e-2}, {12.0, 2e-3}};
  chart.frontLabel = "front";
  chart.targets = {{5.0, 1e-3}};
  chart.targetLabel = "targets";
  return chart;
}

}  // namespace voltra::plot
