// C++ twin of shaders/lib/splat_stack.glsl, in double: what a stack of n equal splats leaves
// in the geometry layer, per fragment of one splat's premultiplied colour times footprint.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace voltra::reference {

struct StackFragment {
  glm::dvec4 over{0.0};  // premultiplied, n splats blended over each other
  double alphaSum = 0.0;
};

inline StackFragment stackFragment(glm::dvec4 splat, double count) {
  const double alpha = splat.a;
  const double covered = alpha >= 1.0 ? 1.0 : -std::expm1(count * std::log1p(-alpha));
  return {glm::dvec4(glm::dvec3(splat) * (covered / alpha), covered), count * alpha};
}

}  // namespace voltra::reference
