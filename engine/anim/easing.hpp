// Easing of each voxel's own parameter t_a at its start and end (thesis future work §8.4,
// transitions D14): increasing maps of [0, 1] onto itself that fix 0, 1/2 and 1. Applied
// in the host's t_a table only, so the departed and arrived sets do not change.
#pragma once

#include "scene/scene_enums.hpp"

namespace voltra::anim {

inline double ease(Easing easing, double u) {
  switch (easing) {
    case Easing::kNone: return u;
    case Easing::kSmoothstep: return u * u * (3.0 - 2.0 * u);
    case Easing::kCubic: {  // ease in and out: 4u^3, then its point reflection about (1/2, 1/2)
      if (u < 0.5) return 4.0 * u * u * u;
      const double v = 1.0 - u;
      return 1.0 - 4.0 * v * v * v;
    }
  }
  return u;
}

}  // namespace voltra::anim
