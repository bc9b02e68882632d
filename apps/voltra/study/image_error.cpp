#include "study/image_error.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace voltra::app {

double psnrOfRmse(double rmse) {
  return rmse > 0.0 ? 20.0 * std::log10(1.0 / rmse) : std::numeric_limits<double>::infinity();
}

ImageError compareRgba(std::span<const float> actual, std::span<const float> reference) {
  if (actual.size() != reference.size() || actual.size() % 4 != 0 || actual.empty()) {
    fail("cannot compare images of ", actual.size() / 4, " and ", reference.size() / 4, " pixels");
  }
  double sumRgb = 0.0, sumAlpha = 0.0, maxAbs = 0.0;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const double d = double(actual[i]) - double(reference[i]);
    (i % 4 == 3 ? sumAlpha : sumRgb) += d * d;
    maxAbs = std::max(maxAbs, std::abs(d));
  }
  const double pixels = double(actual.size() / 4);
  ImageError error;
  error.rmse = std::sqrt((sumRgb + sumAlpha) / (4.0 * pixels));
  error.rmseRgb = std::sqrt(sumRgb / (3.0 * pixels));
  error.maxAbs = maxAbs;
  error.psnr = psnrOfRmse(error.rmse);
  return error;
}

ImageError compareRgb(std::span<const float> actualRgb, std::span<const float> referenceRgba) {
  if (actualRgb.size() % 3 != 0 || referenceRgba.size() % 4 != 0 || actualRgb.size() / 3 != referenceRgba.size() / 4 ||
      actualRgb.empty()) {
    fail("cannot compare images of ", actualRgb.size() / 3, " and ", referenceRgba.size() / 4, " pixels");
  }
  const std::size_t pixels = actualRgb.size() / 3;
  double sum = 0.0, maxAbs = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double d = double(actualRgb[p * 3 + c]) - double(referenceRgba[p * 4 + c]);
      sum += d * d;
      maxAbs = std::max(maxAbs, std::abs(d));
    }
  }
  ImageError error;
  error.rmseRgb = error.rmse = std::sqrt(sum / (3.0 * double(pixels)));
  error.maxAbs = maxAbs;
  error.psnr = psnrOfRmse(error.rmse);
  return error;
}

}  // namespace voltra::app
