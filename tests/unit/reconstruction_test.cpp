// Reconstruction against the analytic Marschner-Lobb function (not only its samples):
// the error of nearest and trilinear reconstruction of the 41^3 volume, at random points.
// The CPU sampler is the twin the GPU images are held to, so this is the GPU's
// reconstruction error too.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "reference/sampling.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

double rmsError(Interpolation interpolation, int size) {
  const Volume volume = generateVolume("marschner-lobb", {size, size, size});
  const reference::VolumeSampler sampler(volume, interpolation, GradientMethod::kStored);
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> inside(1.0, size - 1.0);  // away from the clamped border
  double sum = 0.0;
  const int count = 20000;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 p(inside(random), inside(random), inside(random));
    const glm::dvec3 x = 2.0 * p / double(size) - 1.0;  // index point -> [-1, 1]^3
    const double error = sampler.value(p) - marschnerLobb(x);
    sum += error * error;
  }
  return std::sqrt(sum / count);
}

TEST(Reconstruction, MarschnerLobbErrorsOfNearestAndTrilinear) {
  const double nearest = rmsError(Interpolation::kNearest, 41);
  const double trilinear = rmsError(Interpolation::kTrilinear, 41);
  std::printf("Marschner-Lobb 41^3 RMS reconstruction error: nearest %.4f, trilinear %.4f\n", nearest, trilinear);
  // The signal (f_M = 6) sits near the Nyquist limit of 41 samples: both filters err by
  // several percent of the range; trilinear must beat nearest, and the error must fall
  // as the sampling rate rises (trilinear is second order away from the Nyquist limit).
  EXPECT_LT(trilinear, 0.8 * nearest);
  EXPECT_GT(trilinear, 0.01);
  const double finer = rmsError(Interpolation::kTrilinear, 161);
  EXPECT_LT(finer, 0.2 * trilinear);
  const double nearestFiner = rmsError(Interpolation::kNearest, 161);
  EXPECT_LT(nearestFiner, 0.5 * nearest);  // first order
}

}  // namespace
}  // namespace voltra
