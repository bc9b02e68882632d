// Classification: stored value -> windowed value in [0, 1] -> transfer function lookup.
// The table holds colour and the opacity of one step (already corrected for the step
// length, see engine/volume/transfer_function.cpp), at N entries for windowed values
// i/(N-1), linearly interpolated; it is a 1D image (a 2D N x 1 image costs twice as much on
// lavapipe, whose bilinear filter reads four texels: measured 13% of the bench's unshaded frame).
// Pre-integrated, it is N x N over (back, front) values of a slab
// (engine/volume/preintegration.cpp), bilinear.
// Or, for composite post-classification, no table: the function's ramps evaluated
// exactly (classifyExact; engine/volume/transfer_ramps.hpp says why and when).
// C++ twins: engine/volume/bricking.hpp (WindowMap::apply), engine/volume/transfer_function.hpp
// (TransferLut::lookup), engine/volume/preintegration.hpp (PreintegrationTable::lookup) and
// engine/volume/transfer_ramps.hpp (TransferRamps::classify).
#ifndef VOLTRA_LIB_CLASSIFICATION_GLSL
#define VOLTRA_LIB_CLASSIFICATION_GLSL

#include "shared/raycast_params.h"
#include "lib/opacity.glsl"

// The window is applied after interpolation, so values outside it interpolate as data.
// Subtracting the window's low end first keeps narrow windows exact (WindowMap::apply).
float windowValue(RaycastParams params, float stored) {
  return clamp((stored - params.windowLo) * params.windowScale, 0.0, 1.0);
}

// The table coordinate of entry windowed * (N - 1), for a linear lookup.
float transferCoordinate(RaycastParams params, float windowed) {
  return windowed * params.transferCoordinates.x + params.transferCoordinates.y;
}

float rampWeight(float start, float rate, float bias, float windowed) {
  return clamp((windowed - start) * rate + bias, 0.0, 1.0);
}

// Colour and step opacity at a windowed value, from `alphaRamps` and `colorRamps` ramps
// (specialization constants: the loops unroll, and unused ramps of a capacity are zero).
vec4 classifyExact(RaycastParams params, float windowed, int alphaRamps, int colorRamps, int stepExponent) {
  vec4 f = params.transferBase;
  for (int i = 0; i < alphaRamps; ++i) {
    AlphaRamp r = params.alphaRamps[i];
    f.a += r.delta * rampWeight(r.start, r.rate, r.bias, windowed);
  }
  for (int i = 0; i < colorRamps; ++i) {
    ColorRamp r = params.colorRamps[i];
    f.rgb += r.delta * rampWeight(r.start, r.rate, r.bias, windowed);
  }
  return vec4(f.rgb, opacityForPowerOfTwo(f.a, stepExponent));
}

// The pre-integration table's coordinates of the slab one step long from `front` to `back`.
vec2 slabCoordinates(RaycastParams params, float front, float back) {
  return vec2(back, front) * params.preintegrationCoordinates.x + params.preintegrationCoordinates.y;
}

#endif
