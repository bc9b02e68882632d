// The study's error-versus-time figure: one curve per method (its points by step), dashed
// beside it the method's own error estimates where the study made them, the Pareto front
// of voltra's points, and the peers' points, on log-log axes.
#pragma once

#include <string>
#include <vector>

#include "plot/log_chart.hpp"
#include "study/peers.hpp"
#include "study/results.hpp"

namespace voltra::app {

struct ChartText {
  std::string title;
  std::string subtitle;
};

// Legend labels of the methods, in the order of first appearance: for a
// one-factor-at-a-time design the baseline in full and the others by what they change;
// for a cartesian design what varies between methods.
std::vector<std::string> legendLabels(const Design& design, const std::vector<std::string>& methods,
                                      const std::vector<Configuration>& firstOfEach);

plot::LogLogChart studyChart(const Design& design, const std::vector<StudyRow>& rows,
                             const std::vector<PeerPoint>& peers, PlotMetric metric,
                             const std::vector<plot::ChartPoint>& targets, const ChartText& text);

}  // namespace voltra::app
