#include "scene/output_precision.hpp"

#include <algorithm>
#include <cmath>

namespace voltra {
namespace {

// Measured on the accuracy anchor and seven datasets (docs/accuracy.md, "Early termination
// by output"): the light 0.99 drops is more than an 8-bit image rounds away on 7 of 9 scenes,
// 0.999's on none; 0.9999's stays under a third of the error the scene's step leaves, 0.999's
// reaches four times it.
constexpr double kEightBitThreshold = 0.999;
constexpr double kFineThreshold = 0.9999;

double levels(OutputPrecision precision) { return precision == OutputPrecision::kEightBit ? 255.0 : 65535.0; }

}  // namespace

std::optional<double> autoEarlyTermination(OutputPrecision precision) {
  return precision == OutputPrecision::kEightBit ? kEightBitThreshold : kFineThreshold;
}

void resolveEarlyTermination(Scene& scene, OutputPrecision precision) {
  if (!scene.earlyTerminationAuto) return;
  scene.earlyTermination = autoEarlyTermination(precision);
  scene.earlyTerminationAuto = false;
}

double writtenValue(double value, OutputPrecision precision) {
  if (precision == OutputPrecision::kFloat) return value;
  const double n = levels(precision);
  return std::round(std::clamp(value, 0.0, 1.0) * n) / n;
}

}  // namespace voltra
