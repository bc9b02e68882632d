// The default camera's framing: the nearest perspective eye (or the smallest orthographic
// view) that holds a box's corners with the margin, tight on at least one corner, and a
// file-only scene that frames the object rather than its box.
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "scene/framing.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"

namespace voltra {
namespace {

// The largest offset of a corner from the view's axis, as a fraction of the image's half
// extent there (1: on the image's edge), for an eye `distance` back from `target`.
double largestImageFraction(std::span<const glm::dvec3> corners, glm::dvec3 target, ViewAxes view, double distance,
                            double fovDeg, double aspect) {
  const glm::dvec3 forward = glm::normalize(view.forward);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, view.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const glm::dvec3 eye = target - distance * forward;
  const double tanHalf = std::tan(fovDeg * std::numbers::pi / 360.0);
  double largest = 0.0;
  for (const glm::dvec3& corner : corners) {
    const glm::dvec3 p = corner - eye;
    const double depth = glm::dot(p, forward);
    EXPECT_GT(depth, 0.0) << "every corner in front of the eye";
    largest = std::max({largest, std::abs(glm::dot(p, up)) / (depth * tanHalf),
                        std::abs(glm::dot(p, right)) / (depth * tanHalf * aspect)});
  }
  return largest;
}

TEST(Framing, TheNearestEyeThatHoldsTheBox) {
  const glm::dmat3 sheared(glm::dvec3(1, 0, 0), glm::dvec3(0.2, 1.5, 0), glm::dvec3(0, 0.3, 0.8));
  const BoxCorners corners = worldCorners({2, 3, 1}, {30, 12, 20}, {5, -4, 2}, sheared);
  const glm::dvec3 target = 0.5 * (corners[0] + corners[7]);
  for (const ViewAxes view : {ViewAxes{{0, 0, -1}, {0, 1, 0}}, ViewAxes{{0, 1, 0}, {0, 0, 1}},
                              ViewAxes{glm::normalize(glm::dvec3(1, -2, -1)), {0, 0, 1}}}) {
    for (double aspect : {1.0, 0.5, 2.0}) {
      const double distance = fitPerspectiveDistance(corners, target, view, 30.0, aspect, 1.05);
      // Every corner inside, one on the margin's edge.
      EXPECT_NEAR(largestImageFraction(corners, target, view, distance, 30.0, aspect), 1.0 / 1.05, 1e-9);
      const double height = fitOrthoHeight(corners, target, view, aspect, 1.05);
      const glm::dvec3 right = glm::normalize(glm::cross(view.forward, view.up));
      const glm::dvec3 up = glm::cross(right, glm::normalize(view.forward));
      double half = 0.0;
      for (const glm::dvec3& c : corners) {
        half = std::max({half, std::abs(glm::dot(c - target, up)), std::abs(glm::dot(c - target, right)) / aspect});
      }
      EXPECT_NEAR(height, 2.1 * half, 1e-9);
    }
  }
}

// A ball of radius 4 voxels off-centre in a 64^3 box of zeros (a skull-stripped scan): the default camera looks at
// the ball and stands where its box fills the frame.
TEST(Framing, AFileOnlySceneFramesTheObject) {
  Volume volume({64, 64, 64}, VoxelType::kUint8);
  const glm::dvec3 centre(16, 40, 44);
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool inside = glm::length(glm::dvec3(x, y, z) + 0.5 - centre) < 4.0;
        volume.setRawValue(volume.index(x, y, z), inside ? 200.0 + (x + y + z) % 7 : 0.0);
      }
  Scene scene = parseScene({{"volume", {{"file", "ball.raw"}}}}, "/");
  resolveDefaults(scene, volume);
  EXPECT_LT(glm::length(*scene.camera.target - centre), 1.0);
  // The ball (the sphere through its outer voxels' corners) fills the view and fits in it.
  std::vector<glm::dvec3> sphere;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 32; ++j) {
      const double azimuth = i * std::numbers::pi / 32.0, polar = (j + 0.5) * std::numbers::pi / 32.0;
      sphere.push_back(centre + 4.5 * glm::dvec3(std::sin(polar) * std::cos(azimuth),
                                                 std::sin(polar) * std::sin(azimuth), std::cos(polar)));
    }
  }
  const ViewAxes view{*scene.camera.target - *scene.camera.eye, *scene.camera.up};
  const double fraction = largestImageFraction(sphere, *scene.camera.target, view,
                                               glm::length(*scene.camera.target - *scene.camera.eye), 30.0, 1.0);
  EXPECT_GT(fraction, 0.75);
  EXPECT_LT(fraction, 1.0);
}

}  // namespace
}  // namespace voltra
