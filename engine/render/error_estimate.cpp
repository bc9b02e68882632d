#include "render/error_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/stopwatch.hpp"

namespace voltra::render {

ErrorEstimate estimateError(Renderer& renderer, const Frame& frame, const CameraSettings& camera) {
  Stopwatch time;
  const double step = renderer.scene().step;
  const uint32_t seed = renderer.scene().jitterSeed;
  ErrorEstimate estimate;
  estimate.step = 0.5 * step;
  renderer.setStep(estimate.step);
  if (renderer.scene().jitter) renderer.setJitterSeed(seed + 0x9e3779b9u);
  const Frame finer = renderer.render(camera);
  renderer.setStep(step);
  renderer.setJitterSeed(seed);
  estimate.extraGpuMs = finer.gpuMs;
  if (finer.rgba.size() != frame.rgba.size()) fail("estimateError: frames of different sizes");
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < frame.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      const double d = kRichardsonFactor * std::abs(double(frame.rgba[i + c]) - double(finer.rgba[i + c]));
      sum += d * d;
      estimate.maxAbs = std::max(estimate.maxAbs, d);
      ++count;
    }
  }
  estimate.rmse = std::sqrt(sum / double(std::max<std::size_t>(count, 1)));
  estimate.extraMs = time.elapsedMs();
  return estimate;
}

}  // namespace voltra::render
