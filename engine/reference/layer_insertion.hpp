// C++ twin of shaders/lib/layer_insertion.glsl: the geometry layer composited into a
// composite ray as it passes the layer's depth (or after its last sample), and over or under
// the result of the modes with one depth per ray.
#pragma once

#include <limits>

#include <glm/glm.hpp>

#include "reference/ray_state.hpp"

namespace voltra::reference {

struct LayerState {
  glm::dvec4 color{0.0};
  double t = 0.0;  // depth as a ray distance from the box entry
  bool pending = false;
};

// `depth` from the eye, `tEntry` the ray's box entry from the eye.
inline LayerState beginLayer(glm::dvec4 color, double depth, double tEntry) {
  return {color, depth - tEntry, color.a > 0.0};
}

inline void insertLayerBefore(LayerState& layer, RayState& state, double t) {
  if (!layer.pending || state.done || !(t > layer.t)) return;
  state.color += (1.0 - state.color.a) * layer.color;
  layer.pending = false;
}

inline void insertLayerAtEnd(LayerState& layer, RayState& state) {
  if (layer.pending && !state.done) state.color += (1.0 - state.color.a) * layer.color;
  layer.pending = false;
}

// `rayDepth` from the box entry, +inf where the ray shows nothing.
inline void layerByDepth(LayerState& layer, RayState& state, double rayDepth) {
  if (!layer.pending) return;
  state.color = layer.t <= rayDepth ? layer.color + (1.0 - layer.color.a) * state.color
                                    : state.color + (1.0 - state.color.a) * layer.color;
  layer.pending = false;
}

}  // namespace voltra::reference
