// The scenes the error estimate is held to (tests/gpu/error_estimate_test.cpp and
// error_sources_test.cpp): the accuracy anchor's blobs and transfer function at 64^3,
// Marschner-Lobb and the nucleon dataset at 41^3, on a 32 x 32 image, orthographic from the
// anchor's oblique direction or in perspective; and the truth they are measured against.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/reference_renderer.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {

struct ErrorScene {
  std::string name;
  nlohmann::json volume;
  nlohmann::json window;
  nlohmann::json transferFunction;
  double size = 0.0;            // voxels per side
  std::vector<double> targets;  // RMSE targets --target-rmse is tested at
};

const std::vector<ErrorScene>& errorScenes();

// The scene with no early_termination key: "auto", 0.99 until an output chooses.
nlohmann::json errorSceneDocument(const ErrorScene& scene, bool perspective, bool shaded);

// The reference the truth is measured against: the CPU double-precision renderer at step
// 1/32 voxel, no early termination, no jitter.
inline constexpr double kConvergedStep = 1.0 / 32.0;
reference::ReferenceImage convergedReference(const Scene& scene, const Volume& volume);

// RMSE over the RGB values of an RGBA image against a reference, or another image.
double rgbRmse(const std::vector<float>& rgba, const reference::ReferenceImage& truth);
double rgbRmse(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace voltra::test
