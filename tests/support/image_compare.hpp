// Comparing a GPU frame with a CPU reference image by stated metrics, per channel:
// max abs error and RMSE over RGBA. On failure the test writes actual, expected and
// |difference| x 16 as PNGs to test-output/ in the build tree.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"

namespace voltra::test {

struct ImageError {
  double maxAbs = 0.0;
  double rmse = 0.0;
  glm::ivec2 worstPixel{0};
  int worstChannel = 0;
};

ImageError compareImages(const render::Frame& actual, const reference::ReferenceImage& expected);

// EXPECT-style: returns a failure message, empty when within tolerance.
std::string checkImages(const std::string& name, const render::Frame& actual, const reference::ReferenceImage& expected,
                        double maxAbs, double rmse);

}  // namespace voltra::test
