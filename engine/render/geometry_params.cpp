#include "render/geometry_params.hpp"

#include <cmath>

namespace voltra::render {

PointLimits pointLimits(const gpu::Context& context) {
  if (!context.features().largePoints) return {};
  const gpu::DeviceLimits& limits = context.limits();
  return {std::max(1.0f, limits.pointSizeRange[0]), limits.pointSizeRange[1],
          limits.pointSizeGranularity > 0.0f ? limits.pointSizeGranularity : 1.0f};
}

double splatSizeFactor(SplatKernel kernel) { return kernel == SplatKernel::kGaussian ? 2.5 : 1.0; }

shader::GeometryParams makeGeometryParams(const Scene& scene, const Volume& volume, const ViewFrame& frame,
                                          const TransferLut& splatLut, PointLimits limits) {
  shader::GeometryParams p{};
  p.volumeOrigin = glm::vec3(volume.origin);
  const glm::dmat3 a = volume.indexToWorld();
  for (int c = 0; c < 3; ++c) p.indexToWorld[c] = glm::vec3(a[c]);
  p.volumeDims = volume.dims();
  p.eye = glm::vec3(frame.eye);
  p.forward = glm::vec3(frame.forward);
  p.right = glm::vec3(frame.right);
  p.up = glm::vec3(frame.up);
  p.halfExtent = glm::vec2(frame.halfExtent);
  p.imageSize = glm::vec2(scene.image.width, scene.image.height);
  p.voxelUnit = float(volume.voxelUnit());  // the raycaster's opacity unit
  p.pointScale = float(splatSizeFactor(scene.splats.kernel) * scene.splats.size);
  p.pointSizeMin = limits.minimum;
  p.pointSizeMax = limits.maximum;
  p.pointSizeGranularity = limits.granularity;
  if (splatLut.size > 1) p.transferCoordinates = glm::vec2(splatLut.textureCoordinateMap());
  // Gradients in index space to world space, scaled to one voxel unit (as the raycaster's).
  const glm::dmat3 toWorld = glm::transpose(glm::inverse(a)) * volume.voxelUnit();
  for (int row = 0; row < 3; ++row)
    p.gradientToWorld[row] = glm::vec3(toWorld[0][row], toWorld[1][row], toWorld[2][row]);
  p.lightWorld = glm::vec3(scene.light.direction);
  p.ambient = float(scene.shading.ka);
  p.diffuse = float(scene.shading.kd);
  p.specular = float(scene.shading.ks);
  p.shininess = float(scene.shading.shininess);
  p.zeroGradient = 1e-7f;
  // The volume's depth range from the eye, for OIT's weight.
  const glm::dvec3 centre = volume.origin + a * (glm::dvec3(volume.dims()) * 0.5);
  p.depthScale = float(std::max(glm::length(centre - frame.eye), 1e-6));
  p.diffuseExponent = float(scene.lines.diffuseExponent);
  return p;
}

}  // namespace voltra::render
