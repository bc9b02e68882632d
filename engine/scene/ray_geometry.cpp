#include "scene/ray_geometry.hpp"

#include <algorithm>

#include "volume/volume.hpp"

namespace voltra {

RayGeometry makeRayGeometry(const Scene& scene, const Volume& volume, const CameraSettings& camera) {
  RayGeometry g;
  g.frame = makeViewFrame(camera, scene.image.width, scene.image.height);
  const glm::dmat3 a = volume.indexToWorld();
  const glm::dmat3 inverse = glm::inverse(a);
  g.voxelUnit = volume.voxelUnit();
  g.stepWorld = scene.step * g.voxelUnit;
  g.origin = inverse * (g.frame.eye - volume.origin);
  g.forward = inverse * g.frame.forward;
  g.right = inverse * g.frame.right;
  g.up = inverse * g.frame.up;
  g.gradientToWorld = glm::transpose(inverse) * g.voxelUnit;
  g.boxMax = glm::dvec3(volume.dims());
  // The nearest the volume's bounding sphere comes along the view axis, with a margin.
  const glm::dvec3 centre = volume.origin + a * (g.boxMax * 0.5);
  const double radius = 0.5 * glm::length(a * g.boxMax);
  g.shift = std::max(0.0, glm::dot(centre - g.frame.eye, g.frame.forward) - 1.01 * radius);
  g.shiftedOrigin = g.origin + g.shift * g.forward;
  return g;
}

}  // namespace voltra
