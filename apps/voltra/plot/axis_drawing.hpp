// The log-log chart's axes: decade and minor gridlines inside the frame, the frame, ticks,
// tick labels as 10 with a superscript exponent, and the two axis labels.
#pragma once

#include <cairo.h>

#include "plot/chart_layout.hpp"
#include "plot/log_chart.hpp"

namespace voltra::plot {

// Gridlines only; the caller clips to the plot.
void drawGrid(cairo_t* cr, const ChartLayout& layout);
// The frame, ticks and all the axes' text, outside the plot.
void drawAxes(cairo_t* cr, const ChartLayout& layout, const LogLogChart& chart);

}  // namespace voltra::plot
