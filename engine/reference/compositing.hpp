// C++ twin of shaders/lib/compositing.glsl: front to back (seed 004 eq. 4.9), premultiplied,
// and the background under the result.
#pragma once

#include <glm/glm.hpp>

namespace voltra::reference {

inline void compositeOver(glm::dvec4& accumulated, glm::dvec4 premultiplied) {
  accumulated += (1.0 - accumulated.a) * premultiplied;
}

// `background` straight RGBA.
inline glm::dvec4 overBackground(glm::dvec4 premultiplied, glm::dvec4 background) {
  return premultiplied + (1.0 - premultiplied.a) * glm::dvec4(glm::dvec3(background) * background.a, background.a);
}

}  // namespace voltra::reference
