#include "reference/isosurface.hpp"

#include "reference/shading.hpp"

namespace voltra::reference {

double refineIsoHit(const TraceContext& context, glm::dvec3 p0, glm::dvec3 direction, double tLow, double tHigh,
                    bool aboveAtLow) {
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (tLow + tHigh);
    const bool above = context.windowed(p0 + mid * direction) >= context.scene.iso;
    (above == aboveAtLow ? tLow : tHigh) = mid;
  }
  return 0.5 * (tLow + tHigh);
}

glm::dvec4 shadeIsoHit(const TraceContext& context, glm::dvec3 p, glm::dvec3 view) {
  glm::dvec3 color(context.lut.lookup(context.scene.iso));
  if (context.scene.shading.enabled) color = shadeColor(color, context.shadingTerms(context.gradient(p), view));
  return glm::dvec4(color, 1.0);
}

}  // namespace voltra::reference
