#include "reference/trace_context.hpp"

#include "reference/shading.hpp"

namespace voltra::reference {

TraceContext::TraceContext(const Scene& scene_, const Volume& volume, const CameraSettings& camera)
    : scene(scene_),
      geometry(makeRayGeometry(scene_, volume, camera)),
      sampler(volume, scene_.interpolation, scene_.gradient),
      preintegrated(scene_.classification == Classification::kPreintegrated),
      lut(bakeTransferLut(scene_.transferFunction, scene_.lutSize, preintegrated ? 1.0 : lutStepRatio(scene_))),
      ramps(exactTransfer(scene_)),
      window(makeWindowMap(volume, scene_.window->x, scene_.window->y)),
      needsGradient(scene_.shading.enabled || scene_.gradientOpacity > 0.0) {
  if (preintegrated) preintegration = bakePreintegrationTable(lut, scene.preintegrationSize, scene.step);
  boxHi = glm::dvec3(volume.dims());
  if (scene.renderMode == RenderMode::kHybrid && scene.hybrid.index > 0) {
    boxLo[int(scene.hybrid.axis)] = scene.hybrid.index;
    cropped = true;
  }
}

glm::dvec2 TraceContext::shadingTerms(glm::dvec3 g, glm::dvec3 view) const {
  return blinnPhongTerms(geometry.gradientToWorld * g, glm::length(g) > kZeroGradient, view, light(view),
                         scene.shading);
}

}  // namespace voltra::reference
