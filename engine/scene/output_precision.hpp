// What the precision of the image a scene is written to implies: the values it holds, and
// the "auto" early-termination threshold, which follows it: the light a threshold drops should
// stay under what the image can show (8-bit rounding), or under the step's error (16-bit, float).
#pragma once

#include <optional>

#include "scene/scene.hpp"

namespace voltra {

enum class OutputPrecision { kEightBit, kSixteenBit, kFloat };

// The threshold "auto" takes for an image of `precision` (nullopt: off).
std::optional<double> autoEarlyTermination(OutputPrecision precision);

// Sets an "auto" threshold for `precision`; a threshold the scene names stays.
void resolveEarlyTermination(Scene& scene, OutputPrecision precision);

// The value an image of `precision` holds for `value`, read back in [0, 1]: rounded to
// 255 or 65535 levels after clamping (as image_writer's OpenImageIO conversion does);
// float keeps it.
double writtenValue(double value, OutputPrecision precision);

}  // namespace voltra
