// Tile culling (engine/render/screen_tiles.hpp): the raycaster runs only the image tiles
// whose rays can meet a resident brick. Checked on the CPU against every pixel's ray in
// double precision (no pixel whose ray meets a box may lose its tile), and on the GPU
// on a sparse scene: far fewer tiles run, and the image, background included, still
// matches the CPU reference.
#include <unordered_set>

#include <gtest/gtest.h>

#include "reference/ray.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "render/screen_tiles.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

struct CameraCase {
  std::string name;
  std::string camera;  // the scene's "camera" object
  bool expectCulling;  // some tiles must be left out
};

void PrintTo(const CameraCase& c, std::ostream* out) { *out << c.name; }

// Does the ray through the pixel centre meet the box at some t >= 0?
bool rayMeetsBox(const reference::CameraRay& ray, const render::IndexBox& box) {
  const auto span = reference::intersectBox(ray.origin - box.lo, ray.direction, box.hi - box.lo);
  return span && span->y > std::max(span->x, 0.0);
}

class ScreenTiles : public ::testing::TestWithParam<CameraCase> {};

TEST_P(ScreenTiles, RunsEveryTileWhosePixelRaysMeetABox) {
  const int width = 61;
  const int height = 47;
  nlohmann::json document = {
      {"volume", {{"generate", "sphere"}, {"size", {40, 24, 32}}, {"spacing", {1.0, 1.5, 0.75}}}},
      {"image", {{"width", width}, {"height", height}}},
      {"camera", nlohmann::json::parse(GetParam().camera)}};
  TestScene test = buildScene(document);
  const RayGeometry g = makeRayGeometry(test.scene, test.volume.volume, test.scene.camera);
  // The whole box, a thin slab, a small box off-centre, and a box touching a face.
  const std::vector<render::IndexBox> boxes = {{{0, 0, 0}, {40, 24, 32}},
                                               {{3, 2, 15.5}, {37, 22, 16.5}},
                                               {{30, 3, 4}, {34, 7, 9}},
                                               {{0, 10, 20}, {2.5, 12, 32}}};
  const glm::ivec2 tile(8, 4);
  int boxesInView = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const render::TileSet set = render::visibleTiles(g, {width, height}, tile, std::span(&boxes[b], 1));
    const std::unordered_set<uint32_t> run(set.tiles.begin(), set.tiles.end());
    EXPECT_EQ(set.total(), std::size_t(8 * 12));
    int hits = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        if (!rayMeetsBox(reference::cameraRay(g, width, height, x, y), boxes[b])) continue;
        ++hits;
        EXPECT_TRUE(run.count(render::packTile({x / tile.x, y / tile.y})))
            << GetParam().name << ": box " << b << ", pixel (" << x << ", " << y << ") meets it, its tile is not run";
      }
    }
    boxesInView += hits > 0 ? 1 : 0;
    if (b == 2 && GetParam().expectCulling) {
      EXPECT_LT(set.tiles.size(), set.total() / 2) << GetParam().name << ": a small box runs most tiles";
    }
  }
  EXPECT_GE(boxesInView, 3) << GetParam().name << ": too few boxes in view; the case tests little";
}

const std::vector<CameraCase> kCameras = {
    {"ortho_oblique",
     R"({"projection": "orthographic", "eye": [90, 60, 100], "target": [20, 18, 12], "ortho_height": 70})", true},
    {"perspective_oblique", R"({"eye": [90, 60, 100], "target": [20, 18, 12], "fov_deg": 40})", true},
    // One pixel per voxel down -z: pixel rays run exactly along box faces and edges.
    {"ortho_axis_aligned",
     R"({"projection": "orthographic", "eye": [20, 18, 100], "target": [20, 18, 12], "ortho_height": 47})", true},
    {"perspective_wide_near", R"({"eye": [20, 18, 25], "target": [20, 18, 0], "fov_deg": 150})", false},
    {"perspective_inside", R"({"eye": [20, 18, 12], "target": [40, 18, 12], "fov_deg": 70})", false},
    {"perspective_far_narrow", R"({"eye": [2e7, 1.5e7, 2.5e7], "target": [20, 18, 12], "fov_deg": 0.0003})", false},
};

INSTANTIATE_TEST_SUITE_P(Cameras, ScreenTiles, ::testing::ValuesIn(kCameras),
                         [](const auto& param) { return param.param.name; });

TEST(ScreenTilesBoxes, ResidentBricksMergeIntoBlocksBeyondTheLimit) {
  const BrickLayout layout = makeBrickLayout({64, 64, 64}, 8, 1);
  BrickPlan plan;
  plan.resident.assign(layout.brickCount(), 0);
  const HalfVoxelBox wholeBrick{glm::ivec3(0), glm::ivec3(16)};
  plan.occupancyParts.assign(layout.brickCount(), {wholeBrick, wholeBrick});
  for (std::size_t b = 0; b < layout.brickCount(); b += 3) plan.resident[b] = 1;
  const auto boxes = render::residentBrickBoxes(layout, plan, true);
  EXPECT_EQ(boxes.size(), (layout.brickCount() + 2) / 3);
  const auto merged = render::residentBrickBoxes(layout, plan, true, 64);
  EXPECT_LE(merged.size(), 64u);
  // Every resident brick stays inside some merged box.
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    if (!plan.resident[b]) continue;
    const glm::dvec3 lo(layout.brickCoord(b) * 8);
    bool inside = false;
    for (const auto& box : merged) {
      inside =
          inside || (glm::all(glm::greaterThanEqual(lo, box.lo)) && glm::all(glm::lessThanEqual(lo + 8.0, box.hi)));
    }
    EXPECT_TRUE(inside) << "brick " << b << " lost by merging";
  }
}

class ScreenTilesGpu : public GpuTest {};

TEST_F(ScreenTilesGpu, SparseSceneRunsFewTilesAndStillMatchesTheReference) {
  // Only the sphere's core is opaque: with 8^3 bricks a few central bricks are resident.
  for (const char* camera :
       {R"({"eye": [70, 50, 80], "target": [24, 24, 24], "fov_deg": 50})",
        R"({"projection": "orthographic", "eye": [70, 50, 80], "target": [24, 24, 24], "ortho_height": 70})"}) {
    TestScene test =
        buildScene({{"volume", {{"generate", "sphere"}, {"size", {48, 48, 48}}}},
                    {"brick_size", 8},
                    {"image", {{"width", 96}, {"height", 96}, {"background", {0.2, 0.3, 0.4, 0.5}}}},
                    {"transfer_function",
                     {{"points", {{0.0, 1, 0.5, 0.2, 0.0}, {0.6, 1, 0.5, 0.2, 0.0}, {1.0, 1, 0.9, 0.6, 0.8}}}}},
                    {"camera", nlohmann::json::parse(camera)}});
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::Frame frame = renderer.render();
    // The opaque core, 17 voxels across, spans about a third of the image's width.
    EXPECT_EQ(frame.tilesTotal, 144u);
    EXPECT_LT(frame.tilesRun, frame.tilesTotal * 2 / 5) << camera;
    EXPECT_GT(frame.tilesRun, 0u) << camera;
    const reference::ReferenceImage expected = reference::renderReference(test.scene, test.volume.volume);
    const std::string failure = checkImages(std::string("sparse ") + camera, frame, expected, 2.0 / 255.0, 0.5 / 255.0);
    EXPECT_TRUE(failure.empty()) << failure;
    // Pixels of tiles not run: cleared to what a missing ray writes.
    EXPECT_FLOAT_EQ(frame.rgba[0], 0.2f * 0.5f);
    EXPECT_FLOAT_EQ(frame.rgba[3], 0.5f);
    EXPECT_TRUE(std::isinf(frame.rayInfo[0]));
    EXPECT_EQ(frame.rayInfo[1], 0.0f);
  }
}

}  // namespace
}  // namespace voltra::test
