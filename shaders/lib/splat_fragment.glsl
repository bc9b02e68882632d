// The splat's fragment: its premultiplied colour times the footprint at gl_PointCoord
// (Gaussian or flat); zero alpha where the Gaussian is truncated. C++ twin:
// engine/reference/splat_reference.cpp (the same product per covered pixel).
#ifndef VOLTRA_LIB_SPLAT_FRAGMENT_GLSL
#define VOLTRA_LIB_SPLAT_FRAGMENT_GLSL

#include "shared/geometry_params.h"
#include "lib/splat.glsl"

layout(constant_id = kSplatSpecKernel) const int kKernel = kSplatKernelGaussian;

// False: the fragment lies outside the footprint.
bool splatFragment(vec4 splatColor, vec2 pointCoord, out vec4 color) {
  float footprint = kKernel == kSplatKernelGaussian ? gaussianFootprint(pointCoord) : 1.0;
  color = splatColor * footprint;
  return footprint > 0.0;
}

#endif
