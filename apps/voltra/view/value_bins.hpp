// The counts the transfer-function editor draws under its curve: a fine histogram of the
// volume's raw values taken once, and from it the counts over any window at the editor's
// width, without reading the volume again while the user drags the window's handles.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "volume/volume.hpp"

namespace voltra::view {

struct ValueBins {
  double lo = 0.0, hi = 1.0;  // the finite raw range; bin b covers [lo + b w, lo + (b + 1) w)
  std::vector<std::uint64_t> counts;
};

// `bins` equal bins over the volume's finite range (the maximum falls in the last); NaN and
// infinite voxels are left out.
ValueBins binValues(const Volume& volume, int bins);

// Counts over `window` in `bins` equal bins: each fine bin adds to the display bin its
// centre falls in; fine bins outside the window are left out.
std::vector<double> windowedCounts(const ValueBins& fine, glm::dvec2 window, int bins);

}  // namespace voltra::view
