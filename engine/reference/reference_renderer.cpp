#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "reference/hash.hpp"
#include "reference/ray.hpp"
#include "reference/sampling.hpp"
#include "reference/shading.hpp"
#include "scene/ray_geometry.hpp"
#include "volume/bricking.hpp"
#include "volume/opacity.hpp"
#include "volume/preintegration.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::reference {
namespace {

// Mirrors kZeroGradient in shaders/lib/gradient.glsl.
constexpr double kZeroGradient = 1e-7;
constexpr int kBisectionSteps = 12;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct RayState {
  glm::dvec4 color{0.0};
  double value = 0.0;
  double depth = kInfinity;
  bool done = false;
  bool above = false;
  bool haveSide = false;
  double tSide = 0.0;
  double tHit = 0.0;
  // pre-integration: the windowed value and the shading terms at the front of the next slab
  double front = 0.0;
  glm::dvec2 frontTerms{1.0, 0.0};
};

class Tracer {
 public:
  Tracer(const Scene& scene, const Volume& volume, const CameraSettings& camera)
      : scene_(scene),
        geometry_(makeRayGeometry(scene, volume, camera)),
        sampler_(volume, scene.interpolation, scene.gradient),
        preintegrated_(scene.classification == Classification::kPreintegrated),
        lut_(bakeTransferLut(scene.transferFunction, scene.lutSize, preintegrated_ ? 1.0 : lutStepRatio(scene))),
        ramps_(exactTransfer(scene)),
        window_(makeWindowMap(volume, scene.window->x, scene.window->y)),
        needsGradient_(scene.shading.enabled || scene.gradientOpacity > 0.0) {
    if (preintegrated_) preintegration_ = bakePreintegrationTable(lut_, scene.preintegrationSize, scene.step);
  }

  const RayGeometry& geometry() const { return geometry_; }

  glm::dvec4 trace(int x, int y, double& depth) const {
    const CameraRay ray = cameraRay(geometry_, scene_.image.width, scene_.image.height, x, y);
    RayState state;
    state.value = scene_.mode == BlendMode::kMip ? -1.0 : (scene_.mode == BlendMode::kMinip ? 2.0 : 0.0);
    const auto span = intersectBox(ray.origin, ray.direction, geometry_.boxMax);
    const double tEnter = span ? std::max(span->x, 0.0) : 0.0;
    const double length = span ? span->y - tEnter : 0.0;
    if (length > 0.0) {
      const glm::dvec3 p0 = ray.origin + tEnter * ray.direction;
      const double step = geometry_.stepWorld;
      const double xi = scene_.jitter ? jitterOffset(uint32_t(x), uint32_t(y), scene_.jitterSeed) : 0.5;
      const long long segments = std::max(1ll, (long long)std::ceil(length / step));
      const double lastLength = std::clamp(length - double(segments - 1) * step, 0.0, step);
      const double tLast = double(segments - 1) * step + xi * lastLength;
      const bool slabs = preintegrated_ && scene_.mode == BlendMode::kComposite;
      long long first = 0;
      if (slabs) {
        // The piece before the first sample: a constant slab of its value.
        const double t = segments > 1 ? xi * step : tLast;
        accumulate(state, p0 + t * ray.direction, t, ray.viewWorld, t / step, true);
        first = 1;
      }
      for (long long k = first; k + 1 < segments && !state.done; ++k) {
        const double t = (double(k) + xi) * step;
        accumulate(state, p0 + t * ray.direction, t, ray.viewWorld, 1.0, false);
      }
      if (!state.done && (!slabs || segments > 1)) {
        // Pre-integrated, the slab from the previous sample is longer than the last segment.
        const double ratio = slabs ? 1.0 - xi + xi * lastLength / step : lastLength / step;
        accumulate(state, p0 + tLast * ray.direction, tLast, ray.viewWorld, ratio, false);
      }
      if (!state.done && slabs) {
        accumulate(state, p0 + tLast * ray.direction, tLast, ray.viewWorld, (1.0 - xi) * lastLength / step, true);
      }
      finish(state, p0, ray, tEnter, span->y, length);
    }
    depth = state.depth;
    const glm::dvec4 background = scene_.image.background;
    const glm::dvec4 premultipliedBackground(glm::dvec3(background) * background.a, background.a);
    return state.color + (1.0 - state.color.a) * premultipliedBackground;
  }

 private:
  double windowed(glm::dvec3 p) const { return window_.apply(sampler_.value(p)); }

  glm::dvec3 light(glm::dvec3 view) const { return scene_.light.type == LightType::kHeadlight ? view : scene_.light.direction; }

  glm::dvec2 shadingTerms(glm::dvec3 g, glm::dvec3 view) const {
    return blinnPhongTerms(geometry_.gradientToWorld * g, glm::length(g) > kZeroGradient, view, light(view), scene_.shading);
  }

  // Premultiplied colour and opacity of a segment `ratio` steps long; pre-integrated, of
  // the slab from `front` to p (constant when `constantSlab`), shaded with the mean of
  // the terms at its ends (trapezoid rule). `terms` returns p's shading terms.
  glm::dvec4 classifiedSample(glm::dvec3 p, glm::dvec3 view, double ratio, double front, glm::dvec2 frontTerms,
                              bool constantSlab, glm::dvec2& terms) const {
    const glm::dvec3 g = needsGradient_ ? sampler_.gradient(p) : glm::dvec3(0.0);
    terms = scene_.shading.enabled ? shadingTerms(g, view) : glm::dvec2(1.0, 0.0);
    glm::dvec4 premultiplied;
    if (scene_.classification == Classification::kPre || preintegrated_) {
      glm::dvec2 slabTerms = terms;
      if (preintegrated_) {
        const double back = windowed(p);
        premultiplied = preintegration_->lookup(constantSlab ? back : front, back);
        if (!constantSlab) slabTerms = 0.5 * (frontTerms + terms);
      } else {
        premultiplied = sampler_.classified(p, lut_, window_);
      }
      if (scene_.shading.enabled) {
        premultiplied = glm::dvec4(shadePremultiplied(glm::dvec3(premultiplied), premultiplied.a, slabTerms),
                                   premultiplied.a);
      }
    } else {
      const double w = windowed(p);
      const glm::dvec4 c = ramps_ ? ramps_->classify(w) : lut_.lookup(w);
      const glm::dvec3 color = scene_.shading.enabled ? shadeColor(glm::dvec3(c), terms) : glm::dvec3(c);
      premultiplied = glm::dvec4(color * c.a, c.a);
    }
    if (scene_.gradientOpacity > 0.0) {
      ratio *= std::clamp(glm::length(geometry_.gradientToWorld * g) * window_.scale * scene_.gradientOpacity, 0.0, 1.0);
    }
    if (ratio != 1.0) {
      const double alpha = opacityForLength(premultiplied.a, ratio);
      const double scale = premultiplied.a > 0.0 ? alpha / premultiplied.a : 0.0;
      premultiplied = glm::dvec4(glm::dvec3(premultiplied) * scale, alpha);
    }
    return premultiplied;
  }

  void accumulate(RayState& state, glm::dvec3 p, double t, glm::dvec3 view, double ratio, bool constantSlab) const {
    switch (scene_.mode) {
      case BlendMode::kComposite: {
        glm::dvec2 terms;
        const glm::dvec4 c = classifiedSample(p, view, ratio, state.front, state.frontTerms, constantSlab, terms);
        if (preintegrated_) {
          state.front = windowed(p);
          state.frontTerms = terms;
        }
        compositeOver(state.color, glm::dvec3(c), c.a);
        if (scene_.earlyTermination && state.color.a >= *scene_.earlyTermination) {
          state.done = true;
          state.depth = t;
        }
        break;
      }
      case BlendMode::kMip:
      case BlendMode::kMinip: {
        const double w = windowed(p);
        const bool better = scene_.mode == BlendMode::kMip ? w > state.value : w < state.value;
        if (better) {
          state.value = w;
          state.depth = t;
        }
        break;
      }
      case BlendMode::kAverage:
      case BlendMode::kAdditive: state.value += windowed(p) * ratio; break;
      case BlendMode::kIsosurface: {
        const bool above = windowed(p) >= scene_.iso;
        if (state.haveSide && above != state.above) {
          state.done = true;
          state.tHit = t;
        } else {
          state.above = above;
          state.haveSide = true;
          state.tSide = t;
        }
        break;
      }
    }
  }

  void finish(RayState& state, glm::dvec3 p0, const CameraRay& ray, double tEnter, double tExit, double length) const {
    switch (scene_.mode) {
      case BlendMode::kComposite:
        if (!state.done) state.depth = kInfinity;
        break;
      case BlendMode::kMip:
      case BlendMode::kMinip: {
        const bool sampled = scene_.mode == BlendMode::kMip ? state.value >= 0.0 : state.value <= 1.0;
        const glm::dvec4 c = lut_.lookup(std::clamp(state.value, 0.0, 1.0));
        state.color = sampled ? glm::dvec4(glm::dvec3(c) * c.a, c.a) : glm::dvec4(0.0);
        break;
      }
      case BlendMode::kAverage:
      case BlendMode::kAdditive: {
        const double integral = scene_.mode == BlendMode::kAverage ? state.value * geometry_.stepWorld / length
                                                                  : state.value * geometry_.stepWorld / geometry_.voxelUnit;
        const glm::dvec4 c = lut_.lookup(std::clamp(integral, 0.0, 1.0));
        state.color = glm::dvec4(glm::dvec3(c) * c.a, c.a);
        state.depth = tExit;
        return;
      }
      case BlendMode::kIsosurface:
        if (state.done) {
          double low = state.tSide, high = state.tHit;
          for (int i = 0; i < kBisectionSteps; ++i) {
            const double mid = 0.5 * (low + high);
            const bool above = windowed(p0 + mid * ray.direction) >= scene_.iso;
            (above == state.above ? low : high) = mid;
          }
          const double tHit = 0.5 * (low + high);
          const glm::dvec3 hit = p0 + tHit * ray.direction;
          const glm::dvec4 c = lut_.lookup(scene_.iso);
          glm::dvec3 color(c);
          if (scene_.shading.enabled) color = shadeColor(color, shadingTerms(sampler_.gradient(hit), ray.viewWorld));
          state.color = glm::dvec4(color, 1.0);
          state.depth = tHit;
        }
        break;
    }
    if (std::isfinite(state.depth)) state.depth += tEnter;
  }

  const Scene& scene_;
  RayGeometry geometry_;
  VolumeSampler sampler_;
  bool preintegrated_;
  TransferLut lut_;
  std::optional<TransferRamps> ramps_;  // composite post-classification evaluated exactly, as the GPU does
  std::optional<PreintegrationTable> preintegration_;
  WindowMap window_;
  bool needsGradient_;
};

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Volume& volume, const CameraSettings& camera) {
  const Tracer tracer(scene, volume, camera);
  ReferenceImage image;
  image.width = scene.image.width;
  image.height = scene.image.height;
  image.rgba.resize(std::size_t(image.width) * image.height);
  image.depth.resize(image.rgba.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = std::size_t(y) * image.width + x;
      image.rgba[i] = tracer.trace(x, y, image.depth[i]);
    }
  }
  return image;
}

}  // namespace voltra::reference
