#include "reference/pick.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "reference/ray.hpp"
#include "scene/ray_geometry.hpp"
#include "volume/bricking.hpp"

namespace voltra::reference {

std::optional<PickedVoxel> pickVoxel(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                                     glm::dvec2 pixel, double threshold) {
  if (!scene.window) fail("pickVoxel: the scene's window is not resolved");
  const RayGeometry g = makeRayGeometry(scene, volume, camera);
  const glm::dvec2 size(scene.image.width, scene.image.height);
  // imagePlanePoint at a continuous pixel position.
  const glm::dvec2 q = glm::dvec2(pixel.x - 0.5 * size.x, 0.5 * size.y - pixel.y) * (2.0 * g.frame.halfExtent / size);
  CameraRay ray;
  if (g.frame.perspective) {
    ray.origin = g.origin;
    ray.direction = (g.forward + q.x * g.right + q.y * g.up) / std::sqrt(1.0 + glm::dot(q, q));
  } else {
    ray.origin = g.origin + q.x * g.right + q.y * g.up;
    ray.direction = g.forward;
  }
  const std::optional<glm::dvec2> span = intersectBox(ray.origin, ray.direction, g.boxMax);
  if (!span || span->y <= 0.0) return std::nullopt;
  const WindowMap window = makeWindowMap(volume, scene.window->x, scene.window->y);
  const glm::ivec3 dims = volume.dims();

  // Voxel walk (Amanatides and Woo): t at which the ray crosses the next cell border per axis.
  double t = std::max(0.0, span->x);
  const glm::dvec3 start = ray.origin + t * ray.direction;
  glm::ivec3 cell = glm::clamp(glm::ivec3(glm::floor(start)), glm::ivec3(0), dims - 1);
  glm::ivec3 step(0);
  glm::dvec3 next(std::numeric_limits<double>::infinity()), delta(std::numeric_limits<double>::infinity());
  for (int axis = 0; axis < 3; ++axis) {
    const double d = ray.direction[axis];
    if (d == 0.0) continue;
    step[axis] = d > 0.0 ? 1 : -1;
    const double border = d > 0.0 ? cell[axis] + 1.0 : double(cell[axis]);
    next[axis] = t + (border - start[axis]) / d;
    delta[axis] = 1.0 / std::abs(d);
  }
  const auto toWorld = [&](glm::dvec3 p) { return volume.origin + volume.indexToWorld() * p; };
  while (t < span->y) {
    const double opacity = scene.transferFunction.evaluate(window.apply(volume.storageValueAt(cell))).a;
    if (opacity > threshold) {
      const glm::dvec3 entry = ray.origin + t * ray.direction;
      return PickedVoxel{
          .voxel = cell, .centre = toWorld(glm::dvec3(cell) + 0.5), .entry = toWorld(entry), .distance = t};
    }
    const int axis = next.x <= next.y && next.x <= next.z ? 0 : (next.y <= next.z ? 1 : 2);
    t = next[axis];
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= dims[axis]) break;
    next[axis] += delta[axis];
  }
  return std::nullopt;
}

}  // namespace voltra::reference
