// Classification: stored value -> windowed value in [0, 1] -> transfer function lookup.
// The LUT holds colour and the opacity of one step (already corrected for the step
// length, see engine/volume/transfer_function.cpp), at N entries for windowed values
// i/(N-1), linearly interpolated. C++ twin: engine/reference/classification.hpp.
#ifndef VOLTRA_LIB_CLASSIFICATION_GLSL
#define VOLTRA_LIB_CLASSIFICATION_GLSL

#include "shared/raycast_params.h"

// The window is applied after interpolation, so values outside it interpolate as data.
float windowValue(RaycastParams params, float stored) {
  return clamp(stored * params.window.x + params.window.y, 0.0, 1.0);
}

vec4 lookupTransfer(RaycastParams params, sampler1D lut, float windowed) {
  return textureLod(lut, windowed * params.lut.x + params.lut.y, 0.0);
}

#endif
