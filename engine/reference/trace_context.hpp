// What the reference's rays read, built once per image: the scene, its ray geometry, the
// volume's reconstruction and the classification tables (the same bakes the GPU reads).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "reference/sampling.hpp"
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

  double windowed(glm::dvec3 p) const { return window.apply(sampler.value(p)); }
  glm::dvec3 light(glm::dvec3 view) const {
    return scene.light.type == LightType::kHeadlight ? view : scene.light.direction;
  }
  // Blinn-Phong terms of a sample with index-space gradient g seen along `view`.
  glm::dvec2 shadingTerms(glm::dvec3 g, glm::dvec3 view) const;
};

}  // namespace voltra::reference
