// Per-pixel error terms of an RGBA image (its RGB values) and how they add up: signed
// terms of deterministic sources add value by value, a noise term (an RMS per value) adds
// in quadrature. Pure arithmetic in double precision, for render/error_estimate.hpp.
#pragma once

#include <span>
#include <vector>

namespace voltra::render {

// An error per RGB value of an image, in the order of its pixels (3 per pixel).
using ErrorTerm = std::vector<double>;

struct ErrorSize {
  double rmse = 0.0;    // over every RGB value
  double maxAbs = 0.0;  // the largest of any RGB value
};

// Richardson extrapolation: with an error of order `order` in a resolution h, an image at
// h against one at h / ratio is (1 - ratio^-order) of the first one's error away.
double richardsonFactor(double ratio, double order);

// factor * (a - b) on the RGB of two RGBA images of the same size.
ErrorTerm scaledDifference(std::span<const float> a, std::span<const float> b, double factor);

ErrorSize sizeOf(const ErrorTerm& term);

// The signed terms added value by value; `noise` (may be null) an RMS per value added in
// quadrature: RMSE sqrt(mean(sum^2) + mean(noise^2)), max abs the largest |sum| + |noise|.
// `independent`, an error known only by its size, adds in quadrature too (its max abs to
// the max abs).
ErrorSize combinedSize(const std::vector<const ErrorTerm*>& signedTerms, const ErrorTerm* noise,
                       ErrorSize independent = {});

}  // namespace voltra::render
