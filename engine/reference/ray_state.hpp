// C++ twin of shaders/lib/ray_state.glsl: what a ray carries from sample to sample.
#pragma once

#include <limits>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace voltra::reference {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct RayState {
  glm::dvec4 color{0.0};
  double value = 0.0;
  double depth = kInfinity;
  bool done = false;
  bool above = false;
  bool haveSide = false;
  double tSide = 0.0;
  double tHit = 0.0;
  // pre-integration: the windowed value and the shading terms at the front of the next slab
  double front = 0.0;
  glm::dvec2 frontTerms{1.0, 0.0};
};

inline RayState initialRayState(BlendMode mode) {
  RayState state;
  // Below any windowed value for MIP, above for MinIP, an empty sum otherwise.
  state.value = mode == BlendMode::kMip ? -1.0 : (mode == BlendMode::kMinip ? 2.0 : 0.0);
  return state;
}

}  // namespace voltra::reference
