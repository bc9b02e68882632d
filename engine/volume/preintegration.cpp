#include "volume/preintegration.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "volume/opacity.hpp"

namespace voltra {

glm::dvec4 PreintegrationTable::entry(int front, int back) const {
  const float* p = &rgba[(std::size_t(front) * size + back) * 4];
  return {p[0], p[1], p[2], p[3]};
}

glm::dvec4 PreintegrationTable::lookup(double front, double back) const {
  const double x = std::clamp(back, 0.0, 1.0) * (size - 1);
  const double y = std::clamp(front, 0.0, 1.0) * (size - 1);
  const int i = std::min(int(x), size - 2), j = std::min(int(y), size - 2);
  const double fx = x - i, fy = y - j;
  return (1 - fy) * ((1 - fx) * entry(j, i) + fx * entry(j, i + 1)) +
         fy * ((1 - fx) * entry(j + 1, i) + fx * entry(j + 1, i + 1));
}

double PreintegrationTable::maxOpacity(double lo, double hi) const {
  const int first = std::clamp(int(std::floor(std::clamp(lo, 0.0, 1.0) * (size - 1))), 0, size - 1);
  const int last = std::clamp(int(std::ceil(std::clamp(hi, 0.0, 1.0) * (size - 1))), 0, size - 1);
  double result = 0.0;
  for (int f = first; f <= last; ++f) {
    for (int b = first; b <= last; ++b) result = std::max(result, double(rgba[(std::size_t(f) * size + b) * 4 + 3]));
  }
  return result;
}

PreintegrationTable bakePreintegrationTable(const TransferLut& perVoxel, int size, double stepRatio) {
  if (size < 2) fail("pre-integration table needs at least 2 entries per axis, got ", size);
  if (perVoxel.stepRatio != 1.0) fail("pre-integration needs per-voxel opacities");
  PreintegrationTable table;
  table.size = size;
  table.stepRatio = stepRatio;
  table.rgba.resize(std::size_t(size) * size * 4);
  // Sub-steps: at least 16 per slab and about four per table entry the ramp crosses, so
  // that every feature the table can resolve is integrated.
#pragma omp parallel for schedule(dynamic, 8)
  for (int f = 0; f < size; ++f) {
    for (int b = 0; b < size; ++b) {
      const double front = double(f) / (size - 1), back = double(b) / (size - 1);
      const int substeps = std::max(16, int(std::ceil(4.0 * std::abs(back - front) * (size - 1))));
      const double ratio = stepRatio / substeps;
      glm::dvec3 color(0.0);
      double transmittance = 1.0;
      for (int s = 0; s < substeps; ++s) {
        const double w = front + (back - front) * (s + 0.5) / substeps;
        const glm::dvec4 c = perVoxel.lookup(w);
        const double alpha = opacityForLength(c.a, ratio);
        color += transmittance * alpha * glm::dvec3(c);
        transmittance *= 1.0 - alpha;
      }
      float* out = &table.rgba[(std::size_t(f) * size + b) * 4];
      out[0] = float(color.r);
      out[1] = float(color.g);
      out[2] = float(color.b);
      out[3] = float(1.0 - transmittance);
    }
  }
  return table;
}

}  // namespace voltra
