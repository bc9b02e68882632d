// The host's half of a drawn transition (plan/transition_plan.hpp) without a device: the
// splat list in departure order, each frame's t_a table and the raycaster's crop at the
// subinterval borders, and the neighbourhood's trajectories as the curves the splats follow.
#include <gtest/gtest.h>

#include "anim/bezier.hpp"
#include "anim/voxel_attributes.hpp"
#include "plan/classification_tables.hpp"
#include "plan/transition_plan.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"
#include "volume/splat_visibility.hpp"

namespace voltra {
namespace {

using nlohmann::json;

constexpr uint32_t kSteps = 1u << 24;

struct Built {
  Scene scene;
  Volume volume;
  ClassificationTables tables;
  TransitionModel model;
};

Built build(const json& animation, const json& extra = json::object()) {
  json document = {{"volume", {{"generate", "blobs"}, {"size", {12, 10, 8}}}},
                   {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {0.3, 0.2, 0.4, 0.9, 0.1}, {1, 1, 1, 1, 0.8}}}}},
                   {"animation", animation}};
  document.merge_patch(extra);
  Scene scene = parseScene(document, ".");
  Built b{scene, generateVolume("blobs", {12, 10, 8}, 1.0, scene.volume.type), {}, {}};
  resolveDefaults(b.scene, b.volume);
  b.tables = bakeClassificationTables(b.scene, b.volume);
  b.model = buildTransition(b.scene, b.volume, b.tables);
  return b;
}

TEST(TransitionPlan, SplatListHoldsTheShownVoxelsInDepartureOrder) {
  const Built b = build({{"delay", {{"attribute", "z"}, {"order", "descending"}, {"value", 1}}}});
  std::size_t shown = 0;  // brute force: the voxels the splat table shows
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 12; ++x)
        shown += shownAsSplat(b.tables.splatLut, b.tables.window.apply(b.volume.storageValueAt({x, y, z})));
  ASSERT_TRUE(b.model.active);
  ASSERT_EQ(b.model.splats.splats.size(), shown);
  ASSERT_EQ(b.model.records.size(), shown);
  int lastZ = 1 << 20;
  for (std::size_t i = 0; i < shown; ++i) {
    const int z = int(b.model.splats.splats[i].voxel / (12 * 10));
    EXPECT_LE(z, lastZ) << i;  // descending: high z leaves first
    lastZ = z;
    // Departure position = Q - 1 - level, level = z - lowest occupied z.
    EXPECT_EQ(b.model.records[i].position, uint32_t(b.model.settings.levels - 1 - (z - b.model.levels.firstBin)));
    EXPECT_GE(i, b.model.offsets[b.model.records[i].position]);
    EXPECT_LT(i, b.model.offsets[b.model.records[i].position + 1]);
  }
}

TEST(TransitionPlan, FramesCropTheGridToTheLevelsNotYetDeparted) {
  const Built b = build({{"delay", {{"attribute", "z"}, {"value", 3}}}});
  const int levels = b.model.settings.levels, lowest = b.model.levels.firstBin;
  ASSERT_GE(levels, 4);
  for (int p = 0; p < levels; ++p) {
    // Level p departs after s_p = d p / ((d + 1)(Q - 1)): at s_p it is still in the grid.
    const double sp = 3.0 * p / (4.0 * (levels - 1));
    const uint32_t k = uint32_t(std::floor(sp * kSteps));
    const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, k);
    EXPECT_EQ(frame.state.departed, uint32_t(p)) << p;
    EXPECT_EQ(frame.crop.lo.z, p == 0 ? 0.0 : double(lowest + p)) << p;
    EXPECT_EQ(frame.crop.hi.z, 8.0);
    EXPECT_EQ(frame.crop.lo.x, 0.0);
    EXPECT_EQ(frame.crop.hi.x, 12.0);
    for (int q = 0; q < levels; ++q) {
      const float ta = frame.positionParameters[std::size_t(q)];
      if (q < int(frame.state.arrived)) {
        EXPECT_EQ(ta, 1.0f) << p << " " << q;
      }
      if (q >= int(frame.state.departed)) {
        EXPECT_EQ(ta, 0.0f) << p << " " << q;
      }
    }
  }
  const TransitionFrame end = transitionFrame(b.model, {12, 10, 8}, kSteps);
  EXPECT_EQ(end.keep.kept.x, RaycastKeep::kInf);  // nothing kept: every sample transparent
  EXPECT_FALSE(end.keep.keeps(0.5, 0.0));
  EXPECT_THROW(transitionFrame(b.model, {12, 10, 8}, kSteps + 1), Error);
}

TEST(TransitionPlan, TrajectoriesAreTheCurvesTheSplatsFollow) {
  const json trajectories = {
      {"select", {{"sphere", {{"centre", {6, 5, 4}}, {"diameter", 5}}}}}, {"max_lines", 7}, {"segments", 16}};
  const Built b = build({{"degree", 3}, {"delay", {{"attribute", "intensity"}}}}, {{"trajectories", trajectories}});
  ASSERT_GT(b.model.neighbourhood, 7u);  // capped
  ASSERT_EQ(b.model.trajectories.size(), 7u);
  // The first animated voxels in splat order that the sphere holds, by brute force.
  std::size_t line = 0;
  for (std::size_t i = 0; i < b.model.splats.splats.size() && line < 7; ++i) {
    const uint32_t v = b.model.splats.splats[i].voxel;
    const glm::dvec3 centre(v % 12 + 0.5, (v / 12) % 10 + 0.5, v / 120 + 0.5);  // unit spacing, origin 0
    if (glm::length(centre - glm::dvec3(6, 5, 4)) > 2.5) continue;
    const std::vector<glm::dvec3>& points = b.model.trajectories[line].points;
    ASSERT_EQ(points.size(), 17u);
    EXPECT_EQ(points.front(), centre) << line;
    const glm::dvec3 destination(b.model.records[i].destination[0], b.model.records[i].destination[1],
                                 b.model.records[i].destination[2]);
    EXPECT_LT(glm::length(points.back() - destination), 1e-5 * glm::length(destination)) << line;
    // The shader's float curve (its twin deCasteljau<float>) at every vertex: float rounding.
    const glm::vec3 g(centre), h(destination), lift(b.model.liftWorld), c(b.model.volumeCentre);
    const std::array<glm::vec3, 4> polygon = {g, g + float(b.model.outward) * (g - c), h + lift, h};
    for (int s = 0; s <= 16; ++s) {
      const glm::vec3 onGpu = anim::deCasteljau<float>(polygon, 3, float(s) / 16.0f).position;
      EXPECT_LT(glm::length(glm::dvec3(onGpu) - points[std::size_t(s)]), 1e-5 * (1.0 + glm::length(points[s])))
          << line << " " << s;
    }
    ++line;
  }
  EXPECT_EQ(line, 7u);
}

TEST(TransitionPlan, AHistogramNeighbourhoodDrawsOneLinePerVoxelItHolds) {
  const json rectangle = {{"rectangle", {{"min", {0.2, 0.1}}, {"max", {0.8, 0.5}}}}};
  const json disc = {{"disc", {{"centre", {0.5, 0.3}}, {"radius", 0.2}}}};
  for (const json& region : {rectangle, disc}) {
    const json trajectories = {{"select", {{"histogram", region}}}, {"max_lines", 65536}, {"segments", 4}};
    const Built b = build({{"delay", {{"attribute", "intensity"}}}}, {{"trajectories", trajectories}});
    // Brute force over the animated voxels' attributes, where the 2D histogram places them.
    const anim::VoxelAttributes attributes =
        anim::computeVoxelAttributes(b.volume, b.tables.window, b.tables.splatLut, {});
    std::size_t expected = 0;
    for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
      const glm::dvec2 p(voxel.intensity, voxel.gradient / attributes.gradientMax);
      expected += region.contains("disc") ? glm::length(p - glm::dvec2(0.5, 0.3)) <= 0.2
                                          : p.x >= 0.2 && p.x <= 0.8 && p.y >= 0.1 && p.y <= 0.5;
    }
    EXPECT_GT(expected, 5u) << region;
    EXPECT_LT(expected, attributes.voxels.size()) << region;
    EXPECT_EQ(b.model.neighbourhood, expected) << region;
    EXPECT_EQ(b.model.trajectories.size(), expected) << region;
  }
}

TEST(TransitionPlan, ASelectionHoldingNothingLeavesTheVolumeInTheGrid) {
  const Built b = build({{"delay", {{"attribute", "intensity"}}}, {"select", {{"window", {5, 6}}}}});
  EXPECT_FALSE(b.model.active);
  const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, kSteps / 2);
  EXPECT_EQ(frame.state.splats.count, 0u);
  EXPECT_TRUE(frame.keep.keeps(0.5, 0.0));
}

}  // namespace
}  // namespace voltra
