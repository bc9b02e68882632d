#include "scene/ray_geometry.hpp"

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
  return g;
}

}  // namespace voltra
