// A histogram of the animated voxels as the data of an image on its own (`render_mode`
// histogram2d, histogram_intensity, histogram_gradient; docs/transitions.md): per bin its
// count, the colour the image gives it and, for 1D histograms, its bar's height; the axes'
// ranges in raw units. Bins and bar scale are the scene's `animation` key's, or its defaults.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::anim {

struct HistogramImageData {
  Representation kind = Representation::kHistogram2d;
  int columns = 0;  // intensity bins (gradient bins for histogram_gradient)
  int rows = 1;     // the 2D histogram's gradient bins; 1 for a 1D histogram
  // Per bin, column fastest, row 0 the lowest gradient magnitude.
  std::vector<uint64_t> counts;
  std::vector<glm::dvec3> colours;  // binColour of the bin's transfer-function colour and shade
  std::vector<double> barHeights;   // 1D only: chartBarHeight per bin
  uint64_t maxCount = 0;
  std::size_t voxels = 0;
  HistogramScale scale = HistogramScale::kLog;  // of the 1D bars
  // Horizontal axis: the window in raw values (intensity), or [0, m_max] in raw units per
  // world unit (gradient). Vertical axis of the 2D histogram: [0, m_max] likewise.
  glm::dvec2 xRange{0.0};
  glm::dvec2 yRange{0.0};
};

// The colour of a bin: the hue and saturation (HSV) of the transfer function's colour
// `colour`, with HSV value 0.15 + 0.85 * shade, shade in [0, 1] (black colours count as
// white): a bin holding a voxel is never black, and brightness shows the log count.
glm::dvec3 binColour(glm::dvec3 colour, double shade);

// A 1D bar's height in [0, 1]: log ln(1 + c) / ln(1 + C_max), so that a bin of one voxel
// has a bar; linear c / C_max. 0 for an empty bin.
double chartBarHeight(uint64_t count, uint64_t maxCount, HistogramScale scale);

// `kind` is one of the histograms. `scene` has its defaults resolved. Throws where no voxel
// is animated (the transfer function shows none, or the selection keeps none).
HistogramImageData histogramImageData(const Scene& scene, const Volume& volume, Representation kind);

}  // namespace voltra::anim
