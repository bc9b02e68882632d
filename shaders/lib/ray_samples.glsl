// Where a ray's samples sit: t_k = (k + xi) step from the box entry for the segments
// [k step, (k + 1) step) of the ray inside the box, xi = 1/2 (the midpoint rule) or a
// per-pixel jitter; the last segment is shorter, its sample at xi of its length, its
// opacity corrected for its length. C++ twin: engine/reference/ray_samples.hpp (raySamples).
#ifndef VOLTRA_LIB_RAY_SAMPLES_GLSL
#define VOLTRA_LIB_RAY_SAMPLES_GLSL

struct RaySamples {
  float step;        // world units
  float xi;          // offset of each sample in its segment, in [0, 1)
  int segmentCount;  // at least 1; the regular samples are 0 .. segmentCount - 2
  float lastLength;  // length of the last segment, in (0, step]
  float tLast;       // ray distance of the last sample
};

RaySamples raySamples(float rayLength, float step, float xi) {
  RaySamples s;
  s.step = step;
  s.xi = xi;
  s.segmentCount = max(int(ceil(rayLength / step)), 1);
  s.lastLength = clamp(rayLength - float(s.segmentCount - 1) * step, 0.0, step);
  s.tLast = float(s.segmentCount - 1) * step + xi * s.lastLength;
  return s;
}

float sampleDistance(RaySamples s, int k) { return (float(k) + s.xi) * s.step; }

// Index of the first sample at or after ray distance t, clamped to [0, count] before the
// float becomes an int (t may be +-1e30 for rays parallel to a face).
int firstSampleAtOrAfter(RaySamples s, float t, int count) {
  return int(clamp(ceil(t / s.step - s.xi), 0.0, float(count)));
}

#endif
