// C++ twin of shaders/lib/ray_samples.glsl, in double precision: samples at
// t_k = (k + xi) step from the box entry, the last segment shorter, its sample at xi of
// its length.
#pragma once

#include <algorithm>
#include <cmath>

namespace voltra::reference {

struct RaySamples {
  double step = 0.0;
  double xi = 0.5;
  long long segmentCount = 1;  // the regular samples are 0 .. segmentCount - 2
  double lastLength = 0.0;
  double tLast = 0.0;
  double sampleDistance(long long k) const { return (double(k) + xi) * step; }
};

inline RaySamples raySamples(double rayLength, double step, double xi) {
  RaySamples s;
  s.step = step;
  s.xi = xi;
  s.segmentCount = std::max(1ll, (long long)std::ceil(rayLength / step));
  s.lastLength = std::clamp(rayLength - double(s.segmentCount - 1) * step, 0.0, step);
  s.tLast = double(s.segmentCount - 1) * step + xi * s.lastLength;
  return s;
}

}  // namespace voltra::reference
