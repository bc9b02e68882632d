// The geometry layer meets the volume inside each ray: a composite ray composites the layer
// (splats and lines, premultiplied) as it passes the layer's depth, before the first sample
// behind it, so what lies in front attenuates the layer and the layer attenuates what lies
// behind; a ray that ends first (terminated) hides it, one that leaves the volume first
// composites it after its last sample. The other modes have one depth per ray: the layer goes
// over their result where it lies in front, under it otherwise. C++ twin:
// engine/reference/layer_insertion.hpp (insertLayerBefore, insertLayerAtEnd, layerByDepth).
#ifndef VOLTRA_LIB_LAYER_INSERTION_GLSL
#define VOLTRA_LIB_LAYER_INSERTION_GLSL

#include "lib/ray_state.glsl"

// The layer of this pixel; `depth` from the eye (moments.x / moments.y), `tEntry` the ray's
// box entry from the eye.
void beginLayer(inout RayState state, vec4 layer, vec2 moments, float tEntry) {
  state.layer = layer;
  state.tLayer = moments.y > 0.0 ? moments.x / moments.y - tEntry : 0.0;
  state.layerPending = layer.a > 0.0;
}

// Before a sample at ray distance t (from the box entry) is composited.
void insertLayerBefore(inout RayState state, float t) {
  bool insert = state.layerPending && !state.done && t > state.tLayer;
  state.color += insert ? (1.0 - state.color.a) * state.layer : vec4(0.0);
  state.layerPending = state.layerPending && !insert;
}

// After the ray's last sample, unless it terminated in front of the layer.
void insertLayerAtEnd(inout RayState state) {
  if (state.layerPending && !state.done) state.color += (1.0 - state.color.a) * state.layer;
  state.layerPending = false;
}

// Modes with one depth per ray (`rayDepth` from the box entry, +inf where the ray shows nothing).
void layerByDepth(inout RayState state, float rayDepth) {
  if (!state.layerPending) return;
  state.color = state.tLayer <= rayDepth ? state.layer + (1.0 - state.layer.a) * state.color
                                         : state.color + (1.0 - state.color.a) * state.layer;
  state.layerPending = false;
}

#endif
