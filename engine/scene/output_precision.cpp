#include "scene/output_precision.hpp"

#include <algorithm>
#include <cmath>

namespace voltra {
namespace {

// Measured on the accuracy anchor and seven datasets (docs/accuracy.md, "Early termination
// by output"): 0.99 drops more light than an 8-bit image rounds away on all but one, 0.999
// less on every one; 0.9999 drops under a tenth of the error the default step leaves.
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
