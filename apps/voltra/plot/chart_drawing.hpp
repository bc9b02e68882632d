// Draws a laid-out log-log chart with cairo: title, grid, series, front, targets, axes and
// legend, in that order, on a white background.
#pragma once

#include <cairo.h>

#include "plot/chart_layout.hpp"
#include "plot/log_chart.hpp"

namespace voltra::plot {

// Errors stay in `cr`'s status (cairo's are sticky); the caller checks it afterwards.
void drawChart(cairo_t* cr, const LogLogChart& chart, const ChartLayout& layout);

}  // namespace voltra::plot
