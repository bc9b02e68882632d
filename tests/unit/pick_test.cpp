// Picking on the volume (reference/pick.hpp) in a synthetic volume of a few opaque voxels:
// the ray through a voxel's projected centre hits it, or the nearer one in front of it; a
// ray beside the volume or through clear voxels hits nothing; a camera inside the volume
// hits what lies ahead of its eye, in perspective and orthographic projection.
#include <gtest/gtest.h>

#include "reference/pick.hpp"
#include "scene/view_frame.hpp"

namespace voltra::reference {
namespace {

constexpr int kWidth = 64, kHeight = 48;

struct Fixture {
  Volume volume{glm::ivec3(10, 8, 8), VoxelType::kUint8};
  Scene scene;
  Fixture() {
    volume.spacing = {1.0, 1.0, 2.0};  // anisotropic: world z = 2 * index z
    volume.origin = {-1.0, 0.0, 0.0};
    for (const glm::ivec3 v : {glm::ivec3(6, 2, 5), glm::ivec3(6, 2, 1), glm::ivec3(3, 4, 5)})
      volume.setRawValue(volume.index(v.x, v.y, v.z), 255.0);
    volume.setRawValue(volume.index(1, 1, 7), 100.0);  // windowed 0.39: clear
    scene.image.width = kWidth;
    scene.image.height = kHeight;
    scene.window = glm::dvec2(0.0, 255.0);
    scene.transferFunction =
        TransferFunction({{0.0, {0, 0, 0, 0}}, {0.5, {1, 1, 1, 0}}, {0.6, {1, 1, 1, 1}}, {1.0, {1, 1, 1, 1}}});
  }
  glm::dvec3 centreOf(glm::ivec3 v) const { return volume.origin + (glm::dvec3(v) + 0.5) * volume.spacing; }
};

CameraSettings camera(glm::dvec3 eye, glm::dvec3 target, Projection projection = Projection::kPerspective) {
  CameraSettings c;
  c.projection = projection;
  c.eye = eye;
  c.target = target;
  c.up = glm::dvec3(0.0, 1.0, 0.0);
  c.fovDeg = 40.0;
  c.orthoHeight = 20.0;
  return c;
}

// The continuous pixel a world point projects to (view_frame.hpp's image plane).
glm::dvec2 project(const CameraSettings& c, glm::dvec3 point) {
  const ViewFrame frame = makeViewFrame(c, kWidth, kHeight);
  const glm::dvec3 d = point - frame.eye;
  glm::dvec2 q(glm::dot(d, frame.right), glm::dot(d, frame.up));
  if (frame.perspective) q /= glm::dot(d, frame.forward);
  const glm::dvec2 scale = 2.0 * frame.halfExtent / glm::dvec2(kWidth, kHeight);
  return {q.x / scale.x + 0.5 * kWidth, 0.5 * kHeight - q.y / scale.y};
}

void expectNear(glm::dvec3 a, glm::dvec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(a.z, b.z, 1e-9);
}

TEST(Pick, TheRayThroughAVoxelHitsTheNearestOpaqueVoxel) {
  const Fixture f;
  for (const Projection projection : {Projection::kPerspective, Projection::kOrthographic}) {
    // From +z: voxel (6, 2, 5) lies in front of (6, 2, 1) on the same line of sight.
    const CameraSettings front = camera({4.0, 3.0, 40.0}, {4.0, 3.0, 8.0}, projection);
    const auto hit = pickVoxel(f.scene, f.volume, front, project(front, f.centreOf({6, 2, 5})), 0.5);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->voxel, glm::ivec3(6, 2, 5));
    expectNear(hit->centre, f.centreOf({6, 2, 5}));
    EXPECT_NEAR(hit->entry.z, 12.0, 1e-9);  // the voxel's front face: index z 6, spacing 2
    const auto other = pickVoxel(f.scene, f.volume, front, project(front, f.centreOf({3, 4, 5})), 0.5);
    ASSERT_TRUE(other);
    EXPECT_EQ(other->voxel, glm::ivec3(3, 4, 5));
    // From -z the same line of sight meets (6, 2, 1) first.
    const CameraSettings back = camera({4.0, 3.0, -30.0}, {4.0, 3.0, 8.0}, projection);
    const auto behind = pickVoxel(f.scene, f.volume, back, project(back, f.centreOf({6, 2, 1})), 0.5);
    ASSERT_TRUE(behind);
    EXPECT_EQ(behind->voxel, glm::ivec3(6, 2, 1));
  }
}

TEST(Pick, ARayMissingTheVolumeOrItsOpaqueVoxelsHitsNothing) {
  const Fixture f;
  const CameraSettings front = camera({4.0, 3.0, 40.0}, {4.0, 3.0, 8.0});
  EXPECT_FALSE(pickVoxel(f.scene, f.volume, front, {0.5, 0.5}, 0.5));                             // beside the volume
  EXPECT_FALSE(pickVoxel(f.scene, f.volume, front, project(front, f.centreOf({1, 1, 7})), 0.5));  // clear voxel
  EXPECT_FALSE(pickVoxel(f.scene, f.volume, front, project(front, f.centreOf({5, 5, 5})), 0.5));  // empty line
  // Looking away from the volume: it lies behind the eye.
  const CameraSettings away = camera({4.0, 3.0, 40.0}, {4.0, 3.0, 80.0});
  EXPECT_FALSE(pickVoxel(f.scene, f.volume, away, {0.5 * kWidth, 0.5 * kHeight}, 0.5));
  // A threshold above every opacity.
  EXPECT_FALSE(pickVoxel(f.scene, f.volume, front, project(front, f.centreOf({6, 2, 5})), 1.0));
}

TEST(Pick, ACameraInsideTheVolumeHitsWhatLiesAheadOfIt) {
  const Fixture f;
  // Between (6, 2, 5) and (6, 2, 1), looking down -z: the one behind the eye is left out.
  const glm::dvec3 between = f.centreOf({6, 2, 3});
  const CameraSettings inside = camera(between, between - glm::dvec3(0.0, 0.0, 1.0));
  const auto hit = pickVoxel(f.scene, f.volume, inside, {0.5 * kWidth, 0.5 * kHeight}, 0.5);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->voxel, glm::ivec3(6, 2, 1));
  EXPECT_NEAR(hit->distance, between.z - 4.0, 1e-9);  // to the face at index z 2, world z 4
  // An eye inside an opaque voxel picks that voxel at once.
  const glm::dvec3 within = f.centreOf({3, 4, 5});
  const auto here = pickVoxel(f.scene, f.volume, camera(within, within + glm::dvec3(1.0, 0.0, 0.0)),
                              {0.5 * kWidth, 0.5 * kHeight}, 0.5);
  ASSERT_TRUE(here);
  EXPECT_EQ(here->voxel, glm::ivec3(3, 4, 5));
  EXPECT_EQ(here->distance, 0.0);
}

}  // namespace
}  // namespace voltra::reference
