// What the reference's rays read, built once per image: the scene, its ray geometry, the
// volume's reconstruction and the classification tables (the same bakes the GPU reads).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "reference/highlight.hpp"
#include "reference/sampling.hpp"
#include "reference/voxel_mask_sampling.hpp"
#include "scene/ray_geometry.hpp"
#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/preintegration.hpp"
#include "volume/transfer_function.hpp"
#include "volume/transfer_ramps.hpp"
#include "volume/volume.hpp"

namespace voltra::reference {

// Mirrors kZeroGradient in shaders/lib/gradient.glsl.
constexpr double kZeroGradient = 1e-7;

struct TraceContext {
  TraceContext(const Scene& scene, const Volume& volume, const CameraSettings& camera);

  const Scene& scene;
  RayGeometry geometry;
  VolumeSampler sampler;
  bool preintegrated;
  TransferLut lut;
  std::optional<TransferRamps> ramps;  // composite post-classification evaluated exactly, as the GPU does
  std::optional<PreintegrationTable> preintegration;
  WindowMap window;
  bool needsGradient;
  // The raycaster's box: the volume, or a hybrid split's crop of it, values reconstructed as
  // if the volume ended at its faces.
  glm::dvec3 boxLo{0.0};
  glm::dvec3 boxHi{0.0};
  bool cropped = false;
  const ReferenceHighlight* highlight = nullptr;  // the neighbourhood to tint, if any

  glm::dvec3 reconstructionPoint(glm::dvec3 p) const { return cropped ? glm::clamp(p, boxLo + 0.5, boxHi - 0.5) : p; }
  double windowed(glm::dvec3 p) const { return window.apply(sampler.value(reconstructionPoint(p))); }
  glm::dvec3 gradient(glm::dvec3 p) const { return sampler.gradient(reconstructionPoint(p)); }
  glm::dvec3 light(glm::dvec3 view) const {
    return scene.light.type == LightType::kHeadlight ? view : scene.light.direction;
  }
  // Blinn-Phong terms of a sample with index-space gradient g seen along `view`.
  glm::dvec2 shadingTerms(glm::dvec3 g, glm::dvec3 view) const;
};

}  // namespace voltra::reference
