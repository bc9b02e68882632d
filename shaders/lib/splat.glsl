// A splat's size and footprint. The size is the projected voxel unit times the kernel's
// factor, clamped to the device's point size range and rounded to its granularity (so that
// the rasterizer draws the size asked for). The Gaussian footprint is peak-normalised and
// truncated at the sprite's inscribed circle, shifted to reach zero there, so that opacity
// never exceeds the voxel's (the thesis's eq. 6.1 normalisation does not):
//   G(r) = (exp(-r^2 / (2 s^2)) - exp(-1 / (8 s^2))) / (1 - exp(-1 / (8 s^2))), r <= 1/2,
// r the distance from the sprite's centre in sprite widths, s = 1/6 (docs/rendering.md).
// C++ twin: engine/reference/splat_reference.cpp (splatPointSize, gaussianFootprint).
#ifndef VOLTRA_LIB_SPLAT_GLSL
#define VOLTRA_LIB_SPLAT_GLSL

const float kSplatSigma = 1.0 / 6.0;

float splatPointSize(float projectedVoxelPixels, float scale, float minSize, float maxSize, float granularity) {
  float size = clamp(scale * projectedVoxelPixels, minSize, maxSize);
  return clamp(round(size / granularity) * granularity, minSize, maxSize);
}

// `pointCoord`: gl_PointCoord. Zero outside the circle (the fragment is discarded).
float gaussianFootprint(vec2 pointCoord) {
  vec2 d = pointCoord - 0.5;
  float r2 = dot(d, d);
  if (r2 > 0.25) return 0.0;
  float edge = exp(-0.125 / (kSplatSigma * kSplatSigma));
  return (exp(-r2 / (2.0 * kSplatSigma * kSplatSigma)) - edge) / (1.0 - edge);
}

#endif
