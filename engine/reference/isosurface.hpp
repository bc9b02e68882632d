// C++ twin of shaders/lib/isosurface.glsl: the isosurface's crossing refined by bisection
// and shaded opaque with the transfer function's colour at the iso value.
#pragma once

#include <glm/glm.hpp>

#include "reference/trace_context.hpp"

namespace voltra::reference {

constexpr int kBisectionSteps = 12;

// Between the last sample on one side (tLow, `aboveAtLow`) and the first on the other.
double refineIsoHit(const TraceContext& context, glm::dvec3 p0, glm::dvec3 direction, double tLow, double tHigh,
                    bool aboveAtLow);
glm::dvec4 shadeIsoHit(const TraceContext& context, glm::dvec3 p, glm::dvec3 view);

}  // namespace voltra::reference
