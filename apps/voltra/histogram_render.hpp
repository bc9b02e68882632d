// `render_mode` histogram2d, histogram_intensity and histogram_gradient: the histogram of
// the animated voxels (anim/histogram_image.hpp) as a chart on its own, with labelled axes,
// made on the CPU without a Vulkan device.
#pragma once

#include <vector>

#include "anim/histogram_image.hpp"
#include "plot/histogram_chart.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::app {

struct HistogramRender {
  anim::HistogramImageData data;
  plot::HistogramChart chart;
  plot::HistogramLayout layout;
  std::vector<float> rgba;  // image.width x image.height, premultiplied (opaque), row 0 at the top
};

// `scene` has its defaults resolved and a histogram render mode.
HistogramRender renderHistogram(const Scene& scene, const Volume& volume);

}  // namespace voltra::app
