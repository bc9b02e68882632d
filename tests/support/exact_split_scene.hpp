// The scene in which a split between raycast and splats must not show: 8^3 blobs, nearest
// reconstruction, step 1, flat splats of one pixel, one voxel per pixel in an orthographic
// view along -z. Hybrid splits and frozen transitions must render it as the pure raycast.
#pragma once

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "render/frame.hpp"

namespace voltra::test {

inline nlohmann::json exactSplitScene() {
  return nlohmann::json::parse(R"({
    "volume": {"generate": "blobs", "size": [8, 8, 8]},
    "interpolation": "nearest", "step": 1, "early_termination": false, "transfer_evaluation": "table",
    "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.2, 0.2, 0.3, 0.9, 0.05], [0.6, 0.9, 0.6, 0.3, 0.4],
                                     [1, 1, 1, 1, 0.8]]},
    "splats": {"kernel": "flat"},
    "camera": {"projection": "orthographic", "eye": [4, 4, 30], "target": [4, 4, 4], "up": [0, 1, 0],
               "ortho_height": 8},
    "image": {"width": 8, "height": 8, "background": [0, 0, 0, 1]},
    "tile": [8, 8]})");
}

inline double maxDifference(const render::Frame& a, const render::Frame& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, double(std::abs(a.rgba[i] - b.rgba[i])));
  return worst;
}

}  // namespace voltra::test
