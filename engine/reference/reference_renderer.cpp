#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "reference/blend_modes.hpp"
#include "reference/compositing.hpp"
#include "reference/hash.hpp"
#include "reference/isosurface.hpp"
#include "reference/ray.hpp"
#include "reference/ray_samples.hpp"
#include "reference/ray_state.hpp"
#include "reference/trace_context.hpp"

namespace voltra::reference {
namespace {

// One pixel's ray, in the order of shaders/raycast.comp's main: every sample of the ray
// in the box (no bricks, no skipping: skipped samples contribute exactly zero).
glm::dvec4 traceRay(const TraceContext& context, const LayerImage* layerImage, int x, int y, double& depth) {
  const Scene& scene = context.scene;
  const CameraRay camera = cameraRay(context.geometry, scene.image.width, scene.image.height, x, y);
  auto span = intersectBox(camera.origin - context.boxLo, camera.direction, context.boxHi - context.boxLo);
  const double tEnter = span ? std::max(span->x, 0.0) : 0.0;
  const double rayLength = span ? span->y - tEnter : 0.0;
  RayState state = initialRayState(scene.mode);
  LayerState layer;
  if (layerImage) {
    const std::size_t i = layerImage->index(x, y);
    layer = beginLayer(layerImage->color[i], layerImage->depth(i), tEnter);  // rays start at the eye here
  }

  if (rayLength > 0.0) {
    const glm::dvec3 p0 = camera.origin + tEnter * camera.direction;
    auto at = [&](double t) { return p0 + t * camera.direction; };
    const double xi = scene.jitter ? jitterOffset(uint32_t(x), uint32_t(y), scene.jitterSeed) : 0.5;
    const RaySamples s = raySamples(rayLength, context.geometry.stepWorld, xi);
    const glm::dvec3 view = camera.viewWorld;
    const bool slabs = context.preintegrated && scene.mode == BlendMode::kComposite;

    // The head piece (pre-integration): a constant slab of the first sample's value.
    long long firstRegular = 0;
    if (slabs) {
      const double t = s.segmentCount > 1 ? xi * s.step : s.tLast;
      accumulate(context, state, layer, at(t), t, view, t / s.step, true);
      firstRegular = 1;
    }
    for (long long k = firstRegular; k + 1 < s.segmentCount && !state.done; ++k) {
      accumulate(context, state, layer, at(s.sampleDistance(k)), s.sampleDistance(k), view, 1.0, false);
    }
    // The last sample, of a shorter segment; pre-integrated, the slab from the previous
    // sample (longer than the segment), then the tail piece.
    if (!state.done && (!slabs || s.segmentCount > 1)) {
      const double ratio = slabs ? 1.0 - xi + xi * s.lastLength / s.step : s.lastLength / s.step;
      accumulate(context, state, layer, at(s.tLast), s.tLast, view, ratio, false);
    }
    if (!state.done && slabs)
      accumulate(context, state, layer, at(s.tLast), s.tLast, view, (1.0 - xi) * s.lastLength / s.step, true);

    finishRay(context, state, rayLength, span->y);
    if (scene.mode == BlendMode::kIsosurface && state.done) {
      const double tHit = refineIsoHit(context, p0, camera.direction, state.tSide, state.tHit, state.above);
      state.color = shadeIsoHit(context, at(tHit), view);
      state.depth = tHit;
    }
    const bool depthFromEntry = scene.mode != BlendMode::kAverage && scene.mode != BlendMode::kAdditive;
    if (scene.mode == BlendMode::kComposite) {
      insertLayerAtEnd(layer, state);
    } else {
      const bool shows = scene.mode == BlendMode::kIsosurface ? state.done : state.color.a > 0.0;
      layerByDepth(layer, state, shows ? (depthFromEntry ? state.depth : state.depth - tEnter) : kInfinity);
    }
    if (depthFromEntry && std::isfinite(state.depth)) state.depth += tEnter;
  }
  insertLayerAtEnd(layer, state);  // a ray that misses the volume shows the layer
  depth = state.depth;
  return overBackground(state.color, scene.image.background);
}

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                               const LayerImage* layer, const ReferenceHighlight* highlight) {
  TraceContext context(scene, volume, camera);
  context.highlight = highlight;
  ReferenceImage image;
  image.width = scene.image.width;
  image.height = scene.image.height;
  image.rgba.resize(std::size_t(image.width) * image.height);
  image.depth.resize(image.rgba.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = std::size_t(y) * image.width + x;
      image.rgba[i] = traceRay(context, layer, x, y, image.depth[i]);
    }
  }
  return image;
}

}  // namespace voltra::reference
