// What a ray carries from sample to sample, for every blend mode. C++ twin:
// engine/reference/ray_state.hpp (RayState, initialRayState).
#ifndef VOLTRA_LIB_RAY_STATE_GLSL
#define VOLTRA_LIB_RAY_STATE_GLSL

#include "shared/raycast_params.h"

struct RayState {
  vec4 color;       // premultiplied, composite and isosurface
  float value;      // MIP/MinIP extreme, average/additive sum (in steps)
  float depth;      // termination distance from the ray origin (world units)
  float samples;
  bool done;
  // isosurface: side of the last sample and where it was, and where the side changed
  bool above;
  bool haveSide;
  float tSide;
  float tHit;
  // pre-integration: the windowed value and shading terms at the front of the next slab
  float front;
  vec2 frontTerms;
  bool haveFront;
  // the geometry layer (splats and lines): its premultiplied colour, its depth as a ray
  // distance from the box entry, and whether it still waits to be composited
  vec4 layer;
  float tLayer;
  bool layerPending;
};

// +inf (the bits of IEEE 754's infinity: GLSL has no literal for it).
float infinity() { return uintBitsToFloat(0x7f800000u); }

RayState initialRayState(int mode) {
  RayState state;
  state.color = vec4(0.0);
  // Below any windowed value for MIP, above for MinIP, an empty sum otherwise.
  state.value = mode == kModeMip ? -1.0 : (mode == kModeMinip ? 2.0 : 0.0);
  state.depth = infinity();  // the ray left or missed the volume
  state.samples = 0.0;
  state.done = false;
  state.above = false;
  state.haveSide = false;
  state.tSide = 0.0;
  state.tHit = 0.0;
  state.front = 0.0;
  state.frontTerms = vec2(1.0, 0.0);
  state.haveFront = false;
  state.layer = vec4(0.0);
  state.tLayer = 0.0;
  state.layerPending = false;
  return state;
}

#endif
