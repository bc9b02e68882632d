#include "reference/blend_modes.hpp"

#include <algorithm>

#include "reference/classified_sample.hpp"
#include "reference/compositing.hpp"

namespace voltra::reference {

void accumulate(const TraceContext& context, RayState& state, LayerState& layer, glm::dvec3 p, double t,
                glm::dvec3 view, double ratio, bool constantSlab) {
  const Scene& scene = context.scene;
  switch (scene.mode) {
    case BlendMode::kComposite: {
      glm::dvec2 terms;
      const glm::dvec4 c =
          classifiedSample(context, p, view, ratio, {state.front, state.frontTerms, constantSlab}, terms);
      if (context.preintegrated) {
        state.front = context.windowed(p);
        state.frontTerms = terms;
      }
      insertLayerBefore(layer, state, t);
      compositeOver(state.color, c);
      if (scene.earlyTermination && state.color.a >= *scene.earlyTermination) {
        state.done = true;
        state.depth = t;
      }
      break;
    }
    case BlendMode::kMip:
    case BlendMode::kMinip: {
      const double w = context.windowed(p);
      const bool better = scene.mode == BlendMode::kMip ? w > state.value : w < state.value;
      if (better) {
        state.value = w;
        state.depth = t;
      }
      break;
    }
    case BlendMode::kAverage:
    case BlendMode::kAdditive: state.value += context.windowed(p) * ratio; break;
    case BlendMode::kIsosurface: {
      const bool above = context.windowed(p) >= scene.iso;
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

void finishRay(const TraceContext& context, RayState& state, double rayLength, double tExit) {
  switch (context.scene.mode) {
    case BlendMode::kComposite:
      if (!state.done) state.depth = kInfinity;
      break;
    case BlendMode::kMip:
    case BlendMode::kMinip: {
      const bool sampled = context.scene.mode == BlendMode::kMip ? state.value >= 0.0 : state.value <= 1.0;
      const glm::dvec4 c = context.lut.lookup(std::clamp(state.value, 0.0, 1.0));
      state.color = sampled ? glm::dvec4(glm::dvec3(c) * c.a, c.a) : glm::dvec4(0.0);
      break;
    }
    case BlendMode::kAverage:
    case BlendMode::kAdditive: {
      const double step = context.geometry.stepWorld;
      const double integral = context.scene.mode == BlendMode::kAverage
                                  ? state.value * step / rayLength
                                  : state.value * step / context.geometry.voxelUnit;
      const glm::dvec4 c = context.lut.lookup(std::clamp(integral, 0.0, 1.0));
      state.color = glm::dvec4(glm::dvec3(c) * c.a, c.a);
      state.depth = tExit;
      break;
    }
    case BlendMode::kIsosurface: break;
  }
}

}  // namespace voltra::reference
