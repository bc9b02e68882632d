// How far an image is from the reference, on linear premultiplied RGBA in [0, 1] as
// rendered (no 8-bit rounding, no transfer curve): RMSE over all four channels, RMSE over
// RGB only (the measure of the accuracy anchors in ../shared/bench/workload.md), the
// largest absolute channel difference, and PSNR = 20 log10(1 / rmse).
#pragma once

#include <span>

namespace voltra::app {

struct ImageError {
  double rmse = 0.0;     // RGBA
  double rmseRgb = 0.0;  // RGB
  double maxAbs = 0.0;   // RGBA
  double psnr = 0.0;     // from rmse; +inf for identical images
};

// Both `rgba` spans hold the same number of RGBA pixels; throws voltra::Error otherwise.
ImageError compareRgba(std::span<const float> actual, std::span<const float> reference);
// The same for RGB pixels (peers' 8-bit RGB images): rmse = rmseRgb, psnr from it.
ImageError compareRgb(std::span<const float> actualRgb, std::span<const float> referenceRgba);

double psnrOfRmse(double rmse);

}  // namespace voltra::app
