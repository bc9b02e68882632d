#include "plan/line_colors.hpp"

#include <cmath>

#include "core/error.hpp"
#include "volume/bricking.hpp"

namespace voltra {
namespace {

// Storage value at index-space point p (voxel i's centre at i + 0.5), trilinear, clamped.
double trilinearStorage(const Volume& volume, glm::dvec3 p) {
  const glm::ivec3 dims = volume.dims();
  // Beyond half a voxel outside, the clamped reconstruction is constant: keep the indices small.
  const glm::dvec3 c = glm::clamp(p, glm::dvec3(-1.0), glm::dvec3(dims) + 1.0) - 0.5;
  const glm::dvec3 base = glm::floor(c);
  const glm::dvec3 f = c - base;
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 offset(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::ivec3 i = glm::clamp(glm::ivec3(base) + offset, glm::ivec3(0), dims - 1);
    const glm::dvec3 w = glm::mix(1.0 - f, f, glm::dvec3(offset));
    value += w.x * w.y * w.z * volume.storageValueAt(i);
  }
  return value;
}

}  // namespace

std::vector<std::vector<glm::dvec4>> linePointColors(const Scene& scene, const Volume& volume) {
  const LineSettings& lines = scene.lines;
  std::vector<std::vector<glm::dvec4>> colors;
  colors.reserve(lines.polylines.size());
  if (!lines.colorByValue) {
    for (const Polyline& line : lines.polylines) {
      glm::dvec4 color = line.color.value_or(lines.color);
      color.a *= lines.opacity;
      colors.emplace_back(line.points.size(), color);
    }
    return colors;
  }
  if (!scene.window) fail("the scene's window is not resolved (resolveDefaults comes first)");
  const WindowMap window = makeWindowMap(volume, scene.window->x, scene.window->y);
  const glm::dmat3 worldToIndex = glm::inverse(volume.indexToWorld());
  for (const Polyline& line : lines.polylines) {
    std::vector<glm::dvec4>& out = colors.emplace_back();
    out.reserve(line.points.size());
    for (const glm::dvec3& point : line.points) {
      const glm::dvec3 p = worldToIndex * (point - volume.origin);
      const glm::dvec4 classified = scene.transferFunction.evaluate(window.apply(trilinearStorage(volume, p)));
      out.emplace_back(glm::dvec3(classified), lines.opacity);
    }
  }
  return colors;
}

}  // namespace voltra
