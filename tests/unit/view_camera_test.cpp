// The viewer's camera moves (apps/voltra/view/camera_controller.hpp) against rotations,
// shifts and distances written out by hand.
#include <cmath>
#include <string>
#include <vector>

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

// Patient views, LPS (+x left, +y posterior, +z superior): the eye on the named side, up
// superior (anterior for the superior and inferior views), the image's right the
// radiological one: cross(forward, up).
TEST(ViewCamera, PatientViewsPutTheEyeOnTheNamedSideOfAnLpsPatient) {
  const CameraSettings start = frontCamera(5.0);  // target (1, 2, 3), distance 5
  struct Expected {
    PatientView view;
    glm::dvec3 eye, up, right;
  };
  const Expected expected[] = {
      {PatientView::kAnterior, {1, -3, 3}, {0, 0, 1}, {1, 0, 0}},    // the patient's left on the right
      {PatientView::kPosterior, {1, 7, 3}, {0, 0, 1}, {-1, 0, 0}},   // from behind: the right on the right
      {PatientView::kLeft, {6, 2, 3}, {0, 0, 1}, {0, 1, 0}},         // posterior on the right
      {PatientView::kRight, {-4, 2, 3}, {0, 0, 1}, {0, -1, 0}},      // anterior on the right
      {PatientView::kSuperior, {1, 2, 8}, {0, -1, 0}, {-1, 0, 0}},   // from the head, anterior up
      {PatientView::kInferior, {1, 2, -2}, {0, -1, 0}, {1, 0, 0}}};  // from the feet: left on the right
  for (const Expected& e : expected) {
    SCOPED_TRACE(std::string(patientViewName(e.view)));
    const CameraSettings view = patientView(start, e.view);
    expectNear(*view.eye, e.eye);
    expectNear(*view.target, *start.target);
    expectNear(*view.up, e.up);
    const glm::dvec3 forward = glm::normalize(*view.target - *view.eye);
    expectNear(glm::cross(forward, *view.up), e.right);
    EXPECT_EQ(parsePatientView(patientViewName(e.view)), e.view);
  }
  EXPECT_EQ(parsePatientView("front"), std::nullopt);
  EXPECT_EQ(parsePatientView("+x"), std::nullopt);
}

// The readers hand oblique scans over in LPS world coordinates (origin + direction x index x
// spacing), so a rotated direction matrix moves the voxels, not the patient's sides: the
// anterior view's eye is nearest the most anterior corner of the box (the smallest world y).
TEST(ViewCamera, TheAnteriorViewFacesTheAnteriorCornerOfAnObliqueScan) {
  const double a = 30.0 * kPi / 180.0, b = 20.0 * kPi / 180.0;
  const glm::dmat3 aboutZ(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0),
                          glm::dvec3(0, 0, 1));
  const glm::dmat3 aboutX(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(b), std::sin(b)),
                          glm::dvec3(0, -std::sin(b), std::cos(b)));
  const glm::dmat3 direction = aboutZ * aboutX;                          // columns: the index axes in LPS
  const glm::dvec3 origin(-40.0, 15.0, 7.0), extent(90.0, 120.0, 60.0);  // dims x spacing, mm
  std::vector<glm::dvec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(origin + direction * (extent * glm::dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1)));
  CameraSettings camera;
  camera.target = origin + direction * (0.5 * extent);
  camera.eye = *camera.target + glm::dvec3(0.0, 0.0, 500.0);
  camera.up = glm::dvec3(0.0, 1.0, 0.0);
  const CameraSettings anterior = patientView(camera, PatientView::kAnterior);
  EXPECT_LT(anterior.eye->y, camera.target->y);
  std::size_t nearest = 0, mostAnterior = 0;
  for (std::size_t i = 1; i < corners.size(); ++i) {
    if (glm::length(corners[i] - *anterior.eye) < glm::length(corners[nearest] - *anterior.eye)) nearest = i;
    if (corners[i].y < corners[mostAnterior].y) mostAnterior = i;
  }
  EXPECT_EQ(nearest, mostAnterior);
  // The rotated index axes change nothing of the view itself: it looks along +y (posterior).
  expectNear(glm::normalize(*anterior.target - *anterior.eye), glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_NEAR(glm::length(*anterior.eye - *anterior.target), 500.0, 1e-9);
}

}  // namespace
}  // namespace voltra::view
