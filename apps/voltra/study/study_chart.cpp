#include "study/study_chart.hpp"

#include <algorithm>
#include <map>

namespace voltra::app {
namespace {

constexpr plot::Marker kMarkers[] = {plot::Marker::kCircle,  plot::Marker::kSquare,       plot::Marker::kTriangle,
                                     plot::Marker::kDiamond, plot::Marker::kTriangleDown, plot::Marker::kCross,
                                     plot::Marker::kPlus};

// Peers are hollow, in darker muted tones, and never a cross or plus (the targets' marks).
constexpr plot::Marker kPeerMarkers[] = {plot::Marker::kDiamond, plot::Marker::kTriangleDown, plot::Marker::kSquare,
                                         plot::Marker::kTriangle, plot::Marker::kCircle};
constexpr plot::Color kPeerColors[] = {{0.20f, 0.20f, 0.20f, 1.0f},
                                       {0.55f, 0.30f, 0.10f, 1.0f},
                                       {0.50f, 0.10f, 0.40f, 1.0f},
                                       {0.35f, 0.40f, 0.10f, 1.0f},
                                       {0.10f, 0.30f, 0.45f, 1.0f}};

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : ", ") + part;
  return out;
}

std::vector<Assignment> methodAssignments(const Configuration& configuration) {
  std::vector<Assignment> out;
  for (const auto& a : configuration.assignments) {
    if (a.key != kStepKey) out.push_back(a);
  }
  return out;
}

}  // namespace

std::vector<std::string> legendLabels(const Design& design, const std::vector<std::string>& methods,
                                      const std::vector<Configuration>& firstOfEach) {
  std::vector<std::string> labels;
  if (methods.size() < 2) return methods;
  const std::vector<Assignment> first = methodAssignments(firstOfEach[0]);
  if (design.name == "one-factor-at-a-time") {
    labels.push_back("baseline: " + methods[0]);
    for (std::size_t m = 1; m < methods.size(); ++m) {
      std::vector<std::string> changed;
      for (const Assignment& a : methodAssignments(firstOfEach[m])) {
        const auto same = std::find_if(first.begin(), first.end(),
                                       [&](const Assignment& b) { return b.key == a.key && b.value == a.value; });
        if (same == first.end()) changed.push_back(describeAssignment(a));
      }
      labels.push_back(changed.empty() ? methods[m] : joined(changed));
    }
    return labels;
  }
  // Keys whose value is the same in every method say nothing in a legend.
  std::vector<std::string> varying;
  for (const Assignment& a : first) {
    for (const Configuration& configuration : firstOfEach) {
      const std::string* value = configuration.find(a.key);
      if (!value || *value != a.value) {
        varying.push_back(a.key);
        break;
      }
    }
  }
  for (std::size_t m = 0; m < methods.size(); ++m) {
    std::vector<std::string> parts;
    for (const Assignment& a : methodAssignments(firstOfEach[m])) {
      if (std::find(varying.begin(), varying.end(), a.key) != varying.end()) parts.push_back(describeAssignment(a));
    }
    labels.push_back(parts.empty() ? methods[m] : joined(parts));
  }
  return labels;
}

plot::LogLogChart studyChart(const Design& design, const std::vector<StudyRow>& rows,
                             const std::vector<PeerPoint>& peers, PlotMetric metric,
                             const std::vector<plot::ChartPoint>& targets, const ChartText& text) {
  plot::LogLogChart chart;
  chart.title = text.title;
  chart.subtitle = text.subtitle;
  chart.xLabel = "GPU time per frame, ms (median)";
  chart.yLabel = metric == PlotMetric::kRmseRgb ? "RMSE on RGB in [0,1] vs converged reference"
                                                : "RMSE on RGBA in [0,1] vs converged reference";

  std::vector<std::string> methods;
  std::vector<Configuration> firstOfEach;
  for (const StudyRow& row : rows) {
    if (std::find(methods.begin(), methods.end(), row.method) == methods.end()) {
      methods.push_back(row.method);
      firstOfEach.push_back(row.configuration);
    }
  }
  const std::vector<std::string> labels = legendLabels(design, methods, firstOfEach);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    plot::ChartSeries series;
    series.label = labels[m];
    series.color = plot::seriesColor(m);
    series.marker = kMarkers[m % std::size(kMarkers)];
    plot::ChartSeries estimate = series;
    estimate.label += ": its own error estimate (RGB)";
    estimate.dashed = true;
    estimate.filled = false;
    estimate.points.clear();
    for (const StudyRow& row : rows) {
      if (row.method != methods[m]) continue;
      series.points.push_back({row.gpuMs, metricOf(row, metric)});
      if (row.estimate) estimate.points.push_back({row.gpuMs, row.estimate->rmse});
    }
    chart.series.push_back(std::move(series));
    if (!estimate.points.empty()) chart.series.push_back(std::move(estimate));
  }

  std::vector<std::size_t> frontRows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].pareto) frontRows.push_back(i);
  }
  std::sort(frontRows.begin(), frontRows.end(),
            [&](std::size_t a, std::size_t b) { return rows[a].gpuMs < rows[b].gpuMs; });
  for (std::size_t i : frontRows) chart.front.push_back({rows[i].gpuMs, metricOf(rows[i], metric)});
  chart.frontLabel = "Pareto front of voltra's points";

  // Peers: one hollow-marker curve per renderer, by time. Their figures are RMSE on RGB.
  std::vector<std::string> renderers;
  for (const PeerPoint& peer : peers) {
    if (std::find(renderers.begin(), renderers.end(), peer.renderer) == renderers.end())
      renderers.push_back(peer.renderer);
  }
  for (std::size_t r = 0; r < renderers.size(); ++r) {
    plot::ChartSeries series;
    bool quoted = false;
    std::vector<const PeerPoint*> points;
    for (const PeerPoint& peer : peers) {
      if (peer.renderer == renderers[r] && peer.rmseRgb) points.push_back(&peer);
    }
    std::sort(points.begin(), points.end(), [](const PeerPoint* a, const PeerPoint* b) { return a->ms < b->ms; });
    for (const PeerPoint* peer : points) {
      series.points.push_back({peer->ms, *peer->rmseRgb});
      quoted = quoted || !peer->measured;
    }
    series.label = renderers[r] + (quoted ? ": quoted, not measured here" : ": measured here");
    series.color = kPeerColors[r % std::size(kPeerColors)];
    series.marker = kPeerMarkers[r % std::size(kPeerMarkers)];
    series.filled = false;
    series.lineWidth = 1.5;
    chart.series.push_back(std::move(series));
  }
  chart.targets = targets;
  if (!targets.empty()) chart.targetLabel = "targets";
  return chart;
}

}  // namespace voltra::app
