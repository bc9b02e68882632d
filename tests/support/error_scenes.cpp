#include "support/error_scenes.hpp"

#include <cmath>

namespace voltra::test {

using nlohmann::json;

const std::vector<ErrorScene>& errorScenes() {
  // A transfer function with a kink at every point and opaque tops, so that rays reach the
  // default threshold in the densest parts.
  static const json kSmooth = {{"points",
                                {{0.0, 0.1, 0.2, 0.9, 0.0},
                                 {0.25, 0.1, 0.3, 1.0, 0.0},
                                 {0.5, 0.3, 0.8, 0.6, 0.15},
                                 {0.75, 1.0, 0.6, 0.2, 0.4},
                                 {1.0, 1.0, 1.0, 0.9, 0.9}}}};
  // ../shared/bench/workload-128-oblique.json's.
  static const json kWorkload = {{"points",
                                  {{0.0, 0.2, 0.4, 1.0, 0.0},
                                   {0.078431, 0.2, 0.4, 1.0, 0.0},
                                   {0.235294, 0.33617, 0.468085, 0.880851, 0.004},
                                   {0.470588, 0.540426, 0.570213, 0.702128, 0.04},
                                   {0.784314, 0.812766, 0.706383, 0.46383, 0.3},
                                   {1.0, 1.0, 0.8, 0.3, 0.6}}}};
  static const std::vector<ErrorScene> scenes = {
      {"blobs",
       {{"generate", "blobs"}, {"size", {64, 64, 64}}, {"type", "uint8"}},
       {0, 255},
       kWorkload,
       64.0,
       {3e-3, 1e-3, 2e-4}},
      {"marschner_lobb",
       {{"generate", "marschner-lobb"}, {"size", {41, 41, 41}}},
       {0, 1},
       kSmooth,
       41.0,
       {1e-2, 3e-3, 1e-3}},
      {"nucleon",
       {{"file", sharedDataPath("nucleon/nucleon.raw")}, {"dims", {41, 41, 41}}, {"type", "uint8"}},
       {0, 255},
       kSmooth,
       41.0,
       {1e-2, 3e-3, 5e-4}},
  };
  return scenes;
}

json errorSceneDocument(const ErrorScene& scene, bool perspective, bool shaded) {
  const double c = 0.5 * scene.size;
  // The anchor's direction: azimuth 30 degrees, elevation 20 degrees.
  const double az = 30.0 * M_PI / 180.0, el = 20.0 * M_PI / 180.0;
  const double d[3] = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  const double distance = perspective ? 3.2 * scene.size : 10.0 * scene.size;
  json camera = {{"projection", perspective ? "perspective" : "orthographic"},
                 {"eye", {c + distance * d[0], c + distance * d[1], c + distance * d[2]}},
                 {"target", {c, c, c}},
                 {"up", {0, 1, 0}}};
  if (perspective) {
    camera["fov_deg"] = 30;
  } else {
    camera["ortho_height"] = 1.75 * scene.size;
  }
  return {{"volume", scene.volume},
          {"window", scene.window},
          {"step", 1.0},
          {"shading", shaded},
          {"transfer_function", scene.transferFunction},
          {"camera", camera},
          {"image", {{"width", 32}, {"height", 32}, {"background", {0, 0, 0, 1}}}}};
}

reference::ReferenceImage convergedReference(const Scene& scene, const Volume& volume) {
  Scene converged = scene;
  converged.step = kConvergedStep;
  converged.earlyTermination.reset();
  converged.jitter = false;
  return reference::renderReference(converged, volume);
}

double rgbRmse(const std::vector<float>& rgba, const reference::ReferenceImage& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.rgba.size(); ++i) {
    for (int c = 0; c < 3; ++c) sum += std::pow(double(rgba[4 * i + c]) - truth.rgba[i][c], 2);
  }
  return std::sqrt(sum / (3.0 * double(truth.rgba.size())));
}

double rgbRmse(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) sum += std::pow(double(a[i + c]) - double(b[i + c]), 2);
  }
  return std::sqrt(sum / (3.0 * double(a.size() / 4)));
}

}  // namespace voltra::test
