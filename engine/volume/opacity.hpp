// The optical model's opacity correction, in double precision: opacity is defined per
// unit voxel length, and a segment `ratio` voxel units long has opacity
//   1 - (1 - alpha)^ratio = -expm1(ratio * log1p(-alpha)),
// computed without cancellation for tiny alpha or ratio. Used to bake transfer function
// tables and by the CPU reference; the shader twin is opacityForLength in
// shaders/lib/compositing.glsl.
#pragma once

#include <cmath>

namespace voltra {

inline double opacityForLength(double alpha, double ratio) {
  if (ratio <= 0.0 || alpha <= 0.0) return 0.0;
  if (alpha >= 1.0) return 1.0;
  return -std::expm1(ratio * std::log1p(-alpha));
}

}  // namespace voltra
