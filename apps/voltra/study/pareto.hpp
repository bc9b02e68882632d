// The Pareto front of (time, error) points, both to be small: the points no other point
// beats in both. The study marks it on its plot and in its tables.
#pragma once

#include <span>
#include <vector>

namespace voltra::app {

struct Cost {
  double time = 0.0;
  double error = 0.0;
};

// Indices of the non-dominated points, by increasing time (so decreasing error). Of
// points equal in both, the first is kept; points with a non-finite coordinate are never
// on the front and never dominate.
std::vector<std::size_t> paretoFront(std::span<const Cost> points);

}  // namespace voltra::app
