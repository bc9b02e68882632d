// Classification: stored value -> windowed value in [0, 1] -> transfer function lookup.
// The table holds colour and the opacity of one step (already corrected for the step
// length, see engine/volume/transfer_function.cpp), at N entries for windowed values
// i/(N-1), linearly interpolated; it is a 1D image (a 2D N x 1 image costs twice as much on
// lavapipe, whose bilinear filter reads four texels: measured 13% of the bench's unshaded frame).
// Pre-integrated, it is N x N over (back, front) values of a slab
// (engine/volume/preintegration.cpp), bilinear.
// Or, for composite post-classification, no table: the function's ramps evaluated
// exactly (classifyExact; engine/volume/transfer_ramps.hpp says why and when).
// C++ twins: TransferLut::lookup, PreintegrationTable::lookup and TransferRamps::classify.
#ifndef VOLTRA_LIB_CLASSIFICATION_GLSL
#define VOLTRA_LIB_CLASSIFICATION_GLSL

#include "shared/raycast_params.h"
#include "lib/compositing.glsl"

// The window is applied after interpolation, so values outside it interpolate as data.
// Subtracting the window's low end first keeps narrow windows exact (WindowMap::apply).
float windowValue(RaycastParams params, float stored) {
  return clamp((stored - params.window.y) * params.window.x, 0.0, 1.0);
}

vec4 lookupTransfer(RaycastParams params, sampler1D lut, float windowed) {
  return textureLod(lut, windowed * params.lut.x + params.lut.y, 0.0);
}

float rampWeight(vec4 ramp, float windowed) { return clamp((windowed - ramp.x) * ramp.y + ramp.z, 0.0, 1.0); }

// Colour and step opacity at a windowed value, from `alphaRamps` and `colorRamps` ramps
// (specialization constants: the loops unroll, and unused ramps of a capacity are zero).
vec4 classifyExact(RaycastParams params, float windowed, int alphaRamps, int colorRamps, int stepExponent) {
  vec4 f = params.transferBase;
  for (int i = 0; i < alphaRamps; ++i) f.a += params.alphaRamps[i].w * rampWeight(params.alphaRamps[i], windowed);
  for (int i = 0; i < colorRamps; ++i) f.rgb += params.colorDeltas[i].rgb * rampWeight(params.colorRamps[i], windowed);
  return vec4(f.rgb, opacityForPowerOfTwo(f.a, stepExponent));
}

// Premultiplied colour and opacity of a slab one step long from `front` to `back`.
vec4 lookupSlab(RaycastParams params, sampler2D table, float front, float back) {
  return textureLod(table, vec2(back, front) * params.lut.z + params.lut.w, 0.0);
}

#endif
