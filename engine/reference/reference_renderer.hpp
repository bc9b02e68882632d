// The CPU reference renderer: the same camera, sampling positions, reconstruction,
// classification, shading and compositing as shaders/raycast.comp, in double precision
// and without bricks or empty-space skipping (skipped samples contribute exactly zero,
// so the images must agree). Tests hold the GPU to it; `voltra study` uses it as the
// converged reference.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "reference/geometry_layer.hpp"
#include "reference/highlight.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::reference {

struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec4> rgba;  // premultiplied, over the background
  std::vector<double> depth;     // termination distance, +inf where the ray left or missed
  glm::dvec4 at(int x, int y) const { return rgba[std::size_t(y) * width + x]; }
};

// `scene` must have its defaults resolved (resolveDefaults); `camera` may be an orbit of it.
// `layer`: splats and lines (splat_reference.hpp) the rays insert at its depth, as the
// raycaster does with compositing "in_ray"; a hybrid split's raycast is cropped.
// `highlight`: a neighbourhood whose samples take its tint (post-classification).
ReferenceImage renderReference(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                               const LayerImage* layer = nullptr, const ReferenceHighlight* highlight = nullptr);
inline ReferenceImage renderReference(const Scene& scene, const Volume& volume) {
  return renderReference(scene, volume, scene.camera);
}

}  // namespace voltra::reference
