#include "reference/highlight.hpp"

namespace voltra::reference {

glm::dvec3 highlightedColor(glm::dvec3 color, glm::dvec3 highlight, double strength, double h) {
  return glm::mix(color, highlight, strength * h);
}

}  // namespace voltra::reference
