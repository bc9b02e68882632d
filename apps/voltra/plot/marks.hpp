// The chart's marks as cairo paths: series markers, polylines (solid or dashed), rings and
// the target sign, shared by the plot and the legend's samples.
#pragma once

#include <span>

#include <cairo.h>

#include "plot/chart_layout.hpp"
#include "plot/log_chart.hpp"

namespace voltra::plot {

inline constexpr double kMarkerRadius = 5.0;
inline constexpr double kFrontWidth = 4.0;
inline constexpr double kFrontRingRadius = 9.5;
inline constexpr Color kInk{0.1f, 0.1f, 0.1f, 1.0f};
inline constexpr Color kFrontInk{0.0f, 0.0f, 0.0f, 0.75f};

void setColor(cairo_t* cr, Color color);
// Marker `marker` of `radius` pixels centred at `centre`, filled or outlined.
void drawMarker(cairo_t* cr, Marker marker, Point centre, double radius, Color color, bool filled);
// One stroke through `points`, so that a translucent line does not darken where it
// overlaps itself; `dash` alternates on and off lengths in pixels, empty for solid.
void drawPolyline(cairo_t* cr, std::span<const Point> points, double width, Color color,
                  std::span<const double> dash = {});
void drawRing(cairo_t* cr, Point centre, double radius, double width, Color color);
// A target: a plus in a ring.
void drawTargetMark(cairo_t* cr, Point centre);

}  // namespace voltra::plot
