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

// The same for ratio = 2^e by the shader's route (opacityForPowerOfTwo in
// shaders/lib/compositing.glsl): square roots and products, no logarithm, and no
// cancellation, with b = 1 - alpha:
//   e < 0:  1 - b^(2^e) = alpha / prod_{j=1..-e} (1 + b^(2^-j))
//   e > 0:  1 - b^(2^e) = alpha * prod_{j=0..e-1} (1 + b^(2^j))
// since 1 - x^2 = (1 - x)(1 + x). Tests hold it to opacityForLength.
inline double opacityForPowerOfTwo(double alpha, int exponent) {
  alpha = alpha < 0.0 ? 0.0 : (alpha > 1.0 ? 1.0 : alpha);
  const double remaining = 1.0 - alpha;
  double result = alpha;
  if (exponent < 0) {
    double root = remaining;
    double denominator = 1.0;
    for (int j = 0; j < -exponent; ++j) {
      root = std::sqrt(root);
      denominator *= 1.0 + root;
    }
    result = alpha / denominator;
  } else {
    double power = remaining;
    for (int j = 0; j < exponent; ++j) {
      result *= 1.0 + power;
      power *= power;
    }
  }
  return result;
}

}  // namespace voltra
