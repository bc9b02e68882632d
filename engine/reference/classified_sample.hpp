// C++ twin of shaders/lib/classified_sample.glsl: a sample classified (post, pre or
// pre-integrated), shaded, its opacity corrected for its segment's length and scaled by
// gradient-magnitude modulation; premultiplied.
#pragma once

#include <glm/glm.hpp>

#include "reference/trace_context.hpp"

namespace voltra::reference {

// The slab before a sample, for pre-integration (see the shader's Slab).
struct Slab {
  double front = 0.0;
  glm::dvec2 frontTerms{1.0, 0.0};
  bool constant = false;
};

// A segment `ratio` steps long at p seen along `view`; `terms` returns p's shading terms.
glm::dvec4 classifiedSample(const TraceContext& context, glm::dvec3 p, glm::dvec3 view, double ratio, const Slab& slab,
                            glm::dvec2& terms);

}  // namespace voltra::reference
