// How far a rendered frame is from the converged image, source by source, each estimated
// from one more render of the same view with one setting changed (docs/cli.md, "render"):
// early termination (the same rays continued past the threshold: the light it dropped),
// the step (against half the step), the transfer table and the pre-integration
// table where they are read (Richardson against tables of twice the entries) and jitter's
// noise (another seed at the same step); a splat budget's subset (every splat drawn) and the
// rounding of an 8- or 16-bit output, exactly.
// Signed terms add per pixel; noise in quadrature.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "render/error_terms.hpp"
#include "render/renderer.hpp"
#include "scene/output_precision.hpp"

namespace voltra::render {

// The midpoint rule along rays and linear interpolation in the tables are second order.
inline constexpr double kStepOrder = 2.0;
inline constexpr double kTableOrder = 2.0;
// The sample grids of a step and its half both start half a step into the volume, so they
// are not nested: where a ray's integrand has a kink (every control point of a piecewise-
// linear transfer function, every brick of occupancy it enters) the error at each step is
// h^2 times a periodic function of where the kink falls between samples, with a sign of its
// own. Uncorrelated errors e and e/4 differ by sqrt(1 + 1/16) e, not 3/4 e: the image's
// error is 0.97 |I(h) - I(h/2)|, not Richardson's 4/3, which would put the step term at
// 1.1-1.7x the step's true error on the scenes of tests/gpu/error_estimate_test.cpp.
double stepErrorFactor();

struct SourceEstimate {
  // "early_termination", "splat_budget", "step", "table", "preintegration_table", "jitter",
  // "output_rounding"
  std::string name;
  ErrorSize size;   // estimated error of the frame's RGB in [0, 1] from this source alone
  std::string how;  // what was rendered and how it was turned into the estimate
  double extraMs = 0.0;
  double extraGpuMs = 0.0;
};

struct ErrorEstimate {
  double rmse = 0.0;                    // estimated RMSE of the frame's RGB in [0, 1], all sources together
  double maxAbs = 0.0;                  // estimated max abs error of any RGB value
  std::vector<SourceEstimate> sources;  // only the sources the scene has
  double extraMs = 0.0;                 // wall time the estimate cost (re-baking, renders, read-backs)
  double extraGpuMs = 0.0;
  double step = 0.0;  // the step of the half-step render

  const SourceEstimate* source(std::string_view name) const;
};

// `frame` was rendered by `renderer` with `camera` at its current settings, which are
// restored afterwards (step, early termination, tables, jitter seed); it is written as an
// image of `output` precision.
ErrorEstimate estimateError(Renderer& renderer, const Frame& frame, const CameraSettings& camera,
                            OutputPrecision output = OutputPrecision::kFloat);

// Whether a composite frame has a ray that stopped at the early-termination threshold.
bool anyRayTerminated(const Frame& frame);

}  // namespace voltra::render
