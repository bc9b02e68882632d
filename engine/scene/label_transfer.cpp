#include "scene/label_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra {
namespace {

constexpr unsigned kKellyColours[kLabelPaletteSize] = {
    0xF3C300,  // yellow
    0x875692,  // purple
    0xF38400,  // orange
    0xA1CAF1,  // light blue
    0xBE0032,  // red
    0xC2B280,  // buff
    0x848482,  // grey
    0x008856,  // green
    0xE68FAC,  // purplish pink
    0x0067A5,  // blue
    0xF99379,  // yellowish pink
    0x604E97,  // violet
    0xF6A600,  // orange yellow
    0xB3446C,  // purplish red
    0xDCD300,  // greenish yellow
    0x882D17,  // reddish brown
    0x8DB600,  // yellow green
    0x654522,  // yellowish brown
    0xE25822,  // reddish orange
    0x2B3D26,  // olive green
};

void requireLabels(const std::vector<double>& labels) {
  if (labels.empty()) fail("a label transfer function needs at least one label");
  for (std::size_t i = 1; i < labels.size(); ++i) {
    if (!(labels[i - 1] < labels[i])) fail("label values must be sorted and distinct");
  }
}

}  // namespace

glm::dvec3 labelColour(int rank) {
  const unsigned rgb = kKellyColours[((rank % kLabelPaletteSize) + kLabelPaletteSize) % kLabelPaletteSize];
  return glm::dvec3(double(rgb >> 16 & 0xFF), double(rgb >> 8 & 0xFF), double(rgb & 0xFF)) / 255.0;
}

glm::dvec2 labelWindow(const std::vector<double>& labels) {
  requireLabels(labels);
  return {labels.front() - 0.5, labels.back() + 0.5};
}

TransferFunction labelTransferFunction(const std::vector<double>& labels) {
  const glm::dvec2 window = labelWindow(labels);
  auto windowed = [&](double value) { return (value - window.x) / (window.y - window.x); };
  // Each label's colour and opacity; label 0 borrows the colour of the label after it.
  std::vector<glm::dvec4> rgba(labels.size());
  int rank = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0.0) rgba[i] = glm::dvec4(labelColour(rank++), kLabelOpacity);
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] != 0.0) continue;
    const glm::dvec3 next = i + 1 < labels.size() ? glm::dvec3(rgba[i + 1]) : glm::dvec3(rgba[i > 0 ? i - 1 : i]);
    rgba[i] = glm::dvec4(next, 0.0);
  }
  std::vector<ControlPoint> points{{0.0, rgba.front()}};
  for (std::size_t i = 0; i + 1 < labels.size(); ++i) {
    const double step = windowed(0.5 * (labels[i] + labels[i + 1]));
    points.push_back({step, rgba[i]});
    points.push_back({step, rgba[i + 1]});
  }
  points.push_back({1.0, rgba.back()});
  return TransferFunction(std::move(points));
}

int labelTableSize(const std::vector<double>& labels, int minimum, int maximum) {
  const glm::dvec2 window = labelWindow(labels);
  // The narrowest interval: half the gap to each neighbour (the window's ends are 1/2 away).
  double narrowest = 1.0;
  for (std::size_t i = 0; i + 1 < labels.size(); ++i) narrowest = std::min(narrowest, labels[i + 1] - labels[i]);
  // Entries are (size - 1) / width apart per raw unit; two on each side of a label's value
  // take a half interval of 2 entries.
  const double needed = 4.0 * (window.y - window.x) / narrowest + 1.0;
  return int(std::clamp(std::ceil(needed), double(minimum), double(maximum)));
}

}  // namespace voltra
