// Convergence order of pre-integrated classification with shading, in the double-precision
// reference (the model the GPU is held to): on a smooth transfer function its error
// against a fine post-classified image must fall as the step squared, like the midpoint
// rule of post-classification. Shading a slab with the terms of one end only is first
// order (the error halves with the step); the mean of both ends (trapezoid) is second.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

Scene shadedScene(const std::string& classification, double step) {
  Scene scene = parseScene(nlohmann::json::parse(R"({
    "volume": {"generate": "marschner-lobb", "size": [41, 41, 41]},
    "window": [0, 1], "early_termination": false, "preintegration_size": 256,
    "transfer_function": {"points": [[0, 0.2, 0.4, 1.0, 0.0], [0.4, 0.4, 0.6, 0.9, 0.05], [1, 1.0, 0.7, 0.3, 0.4]]},
    "shading": {"ka": 0.2, "kd": 0.7, "ks": 0.4, "shininess": 12},
    "camera": {"projection": "orthographic", "eye": [90, 70, 100], "target": [20.5, 20.5, 20.5], "ortho_height": 60},
    "image": {"width": 24, "height": 24}
  })"),
                           ".");
  scene.classification = classification == "pre-integrated" ? Classification::kPreintegrated : Classification::kPost;
  scene.step = step;
  return scene;
}

double rmsRgb(const reference::ReferenceImage& a, const reference::ReferenceImage& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(a.rgba[i]) - glm::dvec3(b.rgba[i]);
    sum += glm::dot(d, d);
  }
  return std::sqrt(sum / (3.0 * double(a.rgba.size())));
}

TEST(PreintegrationOrder, ShadedSlabsConvergeAsTheStepSquared) {
  const Volume volume = generateVolume("marschner-lobb", {41, 41, 41});
  auto render = [&](const std::string& classification, double step) {
    Scene scene = shadedScene(classification, step);
    resolveDefaults(scene, volume);
    return reference::renderReference(scene, volume);
  };
  const reference::ReferenceImage converged = render("post", 1.0 / 32.0);
  const double coarse = rmsRgb(render("pre-integrated", 1.0), converged);
  const double fine = rmsRgb(render("pre-integrated", 0.5), converged);
  std::printf("pre-integrated, shaded: RMSE %.3e at step 1, %.3e at step 0.5 (ratio %.2f)\n", coarse, fine,
              coarse / fine);
  // Second order gives a ratio near 4; first order near 2. 3 separates them with room for
  // the table's bilinear lookup and the reference's own error (both far below `fine`).
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_GT(fine, 0.0);
}

}  // namespace
}  // namespace voltra
