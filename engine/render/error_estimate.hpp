// How far a rendered frame is from the converged image, estimated from the frame itself
// and one more render at half the step (Richardson extrapolation). For a quadrature of
// order p, e(h) = (I_h - I_h/2) / (1 - 2^-p): 4/3 of the difference for p = 2, the
// midpoint rule the raycaster uses; 2 for p = 1 (kinks and thin features of the transfer
// function), where 4/3 underestimates by 1.5. Measured against the converged reference
// (tests/gpu/error_estimate_test.cpp), 4/3 overestimates by 1.35-1.6 on Marschner-Lobb and
// nucleon at steps 1 and 0.5: the error falls faster than h^2 there. With jitter the
// second render takes another seed, so the difference also carries the noise.
#pragma once

#include "render/renderer.hpp"

namespace voltra::render {

struct ErrorEstimate {
  double rmse = 0.0;     // estimated RMSE of the frame's RGB in [0, 1]
  double maxAbs = 0.0;   // estimated max abs error of any RGB channel
  double extraMs = 0.0;  // wall time the estimate cost (re-baking, render, read-back)
  double extraGpuMs = 0.0;
  double step = 0.0;  // the step of the second render
};

inline constexpr double kRichardsonFactor = 4.0 / 3.0;

// `frame` was rendered by `renderer` with `camera` at its current step. The renderer's
// step (and jitter seed) are restored afterwards.
ErrorEstimate estimateError(Renderer& renderer, const Frame& frame, const CameraSettings& camera);

}  // namespace voltra::render
