#include "reference/classified_sample.hpp"

#include <algorithm>

#include "reference/shading.hpp"
#include "volume/opacity.hpp"

namespace voltra::reference {

glm::dvec4 classifiedSample(const TraceContext& context, glm::dvec3 p, glm::dvec3 view, double ratio, const Slab& slab,
                            glm::dvec2& terms) {
  const Scene& scene = context.scene;
  const glm::dvec3 g = context.needsGradient ? context.gradient(p) : glm::dvec3(0.0);
  terms = scene.shading.enabled ? context.shadingTerms(g, view) : glm::dvec2(1.0, 0.0);
  glm::dvec4 premultiplied;
  if (scene.classification == Classification::kPre || context.preintegrated) {
    glm::dvec2 slabTerms = terms;
    if (context.preintegrated) {
      const double back = context.windowed(p);
      premultiplied = context.preintegration->lookup(slab.constant ? back : slab.front, back);
      // The trapezoid rule over the slab (the shader says why).
      if (!slab.constant) slabTerms = 0.5 * (slab.frontTerms + terms);
    } else {
      premultiplied = context.sampler.classified(context.reconstructionPoint(p), context.lut, context.window);
    }
    if (scene.shading.enabled) {
      premultiplied =
          glm::dvec4(shadePremultiplied(glm::dvec3(premultiplied), premultiplied.a, slabTerms), premultiplied.a);
    }
  } else {
    const double w = context.windowed(p);
    const glm::dvec4 c = context.ramps ? context.ramps->classify(w) : context.lut.lookup(w);
    glm::dvec3 straight(c);
    if (context.highlight) {
      const NeighbourhoodHighlight& tint = context.highlight->tint;
      straight = highlightedColor(straight, tint.color, tint.strength,
                                  maskWeight(context.highlight->mask, p, scene.interpolation));
    }
    const glm::dvec3 color = scene.shading.enabled ? shadeColor(straight, terms) : straight;
    premultiplied = glm::dvec4(color * c.a, c.a);
  }
  if (scene.gradientOpacity > 0.0) {
    ratio *= std::clamp(
        glm::length(context.geometry.gradientToWorld * g) * context.window.scale * scene.gradientOpacity, 0.0, 1.0);
  }
  if (ratio != 1.0) {
    const double alpha = opacityForLength(premultiplied.a, ratio);
    const double scale = premultiplied.a > 0.0 ? alpha / premultiplied.a : 0.0;
    premultiplied = glm::dvec4(glm::dvec3(premultiplied) * scale, alpha);
  }
  return premultiplied;
}

}  // namespace voltra::reference
