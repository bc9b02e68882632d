// The viewer's camera moves (apps/voltra/view/camera_controller.hpp) against rotations,
// shifts and distances written out by hand.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "view/camera_controller.hpp"

namespace voltra::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

CameraSettings frontCamera(double distance) {
  CameraSettings camera;
  camera.eye = glm::dvec3(1.0, 2.0, 3.0 + distance);
  camera.target = glm::dvec3(1.0, 2.0, 3.0);
  camera.up = glm::dvec3(0.0, 1.0, 0.0);
  camera.fovDeg = 40.0;
  return camera;
}

void expectNear(glm::dvec3 actual, glm::dvec3 expected, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(ViewCamera, AzimuthTurnsTheEyeAboutUpThroughTheTarget) {
  // About +y by +90 degrees, (0, 0, d) turns to (d, 0, 0) (the right-hand rule).
  const CameraSettings turned = orbit(frontCamera(5.0), 90.0, 0.0);
  expectNear(*turned.eye, glm::dvec3(6.0, 2.0, 3.0));
  expectNear(*turned.up, glm::dvec3(0.0, 1.0, 0.0));
  // 30 degrees: (d sin 30, 0, d cos 30).
  const CameraSettings thirty = orbit(frontCamera(5.0), 30.0, 0.0);
  expectNear(*thirty.eye, glm::dvec3(1.0 + 5.0 * 0.5, 2.0, 3.0 + 5.0 * std::sqrt(3.0) / 2.0));
}

TEST(ViewCamera, ElevationRaisesTheEyeAndTurnsUpWithIt) {
  const CameraSettings raised = orbit(frontCamera(5.0), 0.0, 90.0);
  expectNear(*raised.eye, glm::dvec3(1.0, 7.0, 3.0));
  expectNear(*raised.up, glm::dvec3(0.0, 0.0, -1.0));
  // Over the pole and on: 180 degrees looks from behind, upside down, without flipping.
  const CameraSettings over = orbit(frontCamera(5.0), 0.0, 180.0);
  expectNear(*over.eye, glm::dvec3(1.0, 2.0, -2.0));
  expectNear(*over.up, glm::dvec3(0.0, -1.0, 0.0));
}

TEST(ViewCamera, OrbitsKeepTheDistanceAndComeBackAfterAFullTurn) {
  CameraSettings camera = frontCamera(5.0);
  for (int i = 0; i < 36; ++i) camera = orbit(camera, 10.0, 0.0);
  expectNear(*camera.eye, *frontCamera(5.0).eye, 1e-9);
  for (int i = 0; i < 100; ++i) {
    camera = orbit(camera, 7.0, 3.0);
    EXPECT_NEAR(glm::length(*camera.eye - *camera.target), 5.0, 1e-9);
    EXPECT_NEAR(glm::dot(glm::normalize(*camera.target - *camera.eye), glm::normalize(*camera.up)), 0.0, 1e-9);
  }
}

TEST(ViewCamera, PanMovesEyeAndTargetByViewHeights) {
  // The view's height at the target: 2 d tan(fov / 2).
  const double height = 2.0 * 5.0 * std::tan(20.0 * kPi / 180.0);
  const CameraSettings moved = pan(frontCamera(5.0), {1.0, -0.5});
  expectNear(*moved.eye - *frontCamera(5.0).eye, glm::dvec3(height, -0.5 * height, 0.0));
  expectNear(*moved.target - *frontCamera(5.0).target, glm::dvec3(height, -0.5 * height, 0.0));
  CameraSettings ortho = frontCamera(5.0);
  ortho.projection = Projection::kOrthographic;
  ortho.orthoHeight = 8.0;
  expectNear(*pan(ortho, {0.0, 0.25}).target, glm::dvec3(1.0, 4.0, 3.0));
}

TEST(ViewCamera, ZoomDividesTheDistanceOrTheOrthoHeight) {
  expectNear(*zoom(frontCamera(5.0), 2.0).eye, glm::dvec3(1.0, 2.0, 5.5));
  CameraSettings ortho = frontCamera(5.0);
  ortho.projection = Projection::kOrthographic;
  ortho.orthoHeight = 8.0;
  EXPECT_DOUBLE_EQ(*zoom(ortho, 4.0).orthoHeight, 2.0);
  expectNear(*zoom(ortho, 4.0).eye, *ortho.eye);
  EXPECT_THROW(zoom(frontCamera(5.0), 0.0), Error);
  EXPECT_THROW(zoom(frontCamera(5.0), std::nan("")), Error);
}

TEST(ViewCamera, AxisViewsLookAlongTheAxisWithAnUpAcrossIt) {
  const CameraSettings camera = orbit(frontCamera(5.0), 33.0, 12.0);
  const CameraSettings fromX = axisView(camera, AxisView::kPlusX, {0.0, 1.0, 0.0});
  expectNear(*fromX.eye, glm::dvec3(6.0, 2.0, 3.0), 1e-9);
  expectNear(*fromX.up, glm::dvec3(0.0, 1.0, 0.0));
  const CameraSettings fromBelow = axisView(camera, AxisView::kMinusY, {0.0, 1.0, 0.0});
  expectNear(*fromBelow.eye, glm::dvec3(1.0, -3.0, 3.0), 1e-9);
  expectNear(*fromBelow.up, glm::dvec3(0.0, 0.0, 1.0));
  // A patient frame's up is +z: the views along z take +y.
  const CameraSettings fromAbove = axisView(camera, AxisView::kPlusZ, {0.0, 0.0, 1.0});
  expectNear(*fromAbove.eye, glm::dvec3(1.0, 2.0, 8.0), 1e-9);
  expectNear(*fromAbove.up, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_EQ(parseAxisView("-z"), AxisView::kMinusZ);
  EXPECT_EQ(parseAxisView("z"), std::nullopt);
}

}  // namespace
}  // namespace voltra::view
