// The host's half of a drawn transition (plan/transition_plan.hpp) without a device: the
// splat list in departure order, each frame's t_a table and the raycaster's crop at the
// subinterval borders, the neighbourhood's trajectories as the curves the splats follow, and
// weight states' blended ends and grid shares (D8).
#include <gtest/gtest.h>

#include "anim/bezier.hpp"
#include "anim/polygon_weights.hpp"
#include "anim/representation.hpp"
#include "anim/voxel_attributes.hpp"
#include "plan/classification_tables.hpp"
#include "plan/transition_plan.hpp"
#include "scene/placement.hpp"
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

glm::dvec3 toDouble(const float (&p)[3]) { return {p[0], p[1], p[2]}; }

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

TEST(TransitionPlan, TrajectoriesAreTheNeighbourhoodsCurvesInSplatOrder) {
  const json trajectories = {
      {"select", {{"sphere", {{"centre", {6, 5, 4}}, {"diameter", 5}}}}}, {"max_lines", 7}, {"segments", 16}};
  const Built b = build({{"degree", 3}, {"delay", {{"attribute", "intensity"}}}}, {{"trajectories", trajectories}});
  ASSERT_GT(b.model.neighbourhood, 7u);  // capped
  ASSERT_EQ(b.model.trajectories.sources.size(), 7u);
  EXPECT_EQ(b.model.trajectories.segments, 16);
  // The first animated voxels in splat order that the sphere holds, by brute force: each
  // line's ends are its splat's, its colour the transfer function's at its value.
  std::size_t line = 0;
  for (std::size_t i = 0; i < b.model.splats.splats.size() && line < 7; ++i) {
    const uint32_t v = b.model.splats.splats[i].voxel;
    const glm::dvec3 centre(v % 12 + 0.5, (v / 12) % 10 + 0.5, v / 120 + 0.5);  // unit spacing, origin 0
    if (glm::length(centre - glm::dvec3(6, 5, 4)) > 2.5) continue;
    const shader::TrajectorySource& source = b.model.trajectories.sources[line];
    EXPECT_EQ(toDouble(source.origin), centre) << line;
    EXPECT_EQ(toDouble(source.destination), toDouble(b.model.records[i].destination)) << line;
    const glm::dvec3 colour(b.scene.transferFunction.evaluate(b.model.splats.splats[i].windowed));
    EXPECT_NEAR(source.color.r, colour.r, 1e-6) << line;
    EXPECT_NEAR(source.color.b, colour.b, 1e-6) << line;
    EXPECT_EQ(source.color.a, 1.0f);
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
    EXPECT_EQ(b.model.trajectories.sources.size(), expected) << region;
  }
}

// A sphere selected with a delay by z: the mask holds the voxels whose centres the sphere
// holds (brute force here), and a sample stays where its plane is kept or the mask says it
// lies outside the sphere; no crop.
TEST(TransitionPlan, APositionalSelectionKeepsItsOutsideAndComparesCoordinates) {
  const glm::dvec3 centre(5.0, 4.0, 3.5);
  const Built b = build({{"delay", {{"attribute", "z"}, {"value", 3}}},
                         {"select", {{"sphere", {{"centre", {centre.x, centre.y, centre.z}}, {"diameter", 6}}}}}});
  ASSERT_TRUE(b.model.positional);
  ASSERT_FALSE(b.model.selection.empty());
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 12; ++x) {
        const bool inside = glm::length(glm::dvec3(x, y, z) + 0.5 - centre) <= 3.0;
        EXPECT_EQ(b.model.selection.at({x, y, z}), inside ? 1.0 : 0.0) << x << " " << y << " " << z;
      }
  const int levels = b.model.settings.levels, lowest = b.model.levels.firstBin;
  ASSERT_GE(levels, 3);
  // Once level 1 has left (but not level 2): planes from lowest + 2 on are kept.
  const uint32_t k = uint32_t(std::ceil(3.0 * 1.5 / (4.0 * (levels - 1)) * kSteps));
  const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, k);
  ASSERT_EQ(frame.state.departed, 2u);
  EXPECT_FALSE(frame.crop.cropped);
  EXPECT_EQ(frame.keep.rule, shader::kKeepByCoordinate);
  EXPECT_EQ(frame.keep.axis, 2);
  EXPECT_EQ(frame.keep.kept.x, double(lowest + 2));
  const glm::dvec3 left(5.5, 4.5, lowest + 1.5), kept(5.5, 4.5, lowest + 2.5);
  EXPECT_FALSE(frame.keep.keeps(0.5, 0.0, left, 1.0));  // selected, its plane gone
  EXPECT_TRUE(frame.keep.keeps(0.5, 0.0, left, 0.0));   // outside the sphere: stays
  EXPECT_TRUE(frame.keep.keeps(0.5, 0.0, kept, 1.0));
  EXPECT_TRUE(transitionFrame(b.model, {12, 10, 8}, kSteps).keep.keeps(0.5, 0.0, left, 0.0));
  EXPECT_FALSE(transitionFrame(b.model, {12, 10, 8}, kSteps).keep.keeps(0.5, 0.0, kept, 1.0));
}

TEST(TransitionPlan, ASelectionHoldingNothingLeavesTheVolumeInTheGrid) {
  const Built b = build({{"delay", {{"attribute", "intensity"}}}, {"select", {{"window", {5, 6}}}}});
  EXPECT_FALSE(b.model.active);
  const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, kSteps / 2);
  EXPECT_EQ(frame.state.splats.count, 0u);
  EXPECT_TRUE(frame.keep.keeps(0.5, 0.0));
}

json threeEndpoints(const json& from, const json& to) {
  return {{"representations", {"volume", "histogram2d", "histogram_intensity"}}, {"from", from}, {"to", to}};
}

TEST(TransitionPlan, WeightStatesBlendTheEndpointsPositions) {
  const Built b = build({{"endpoints", threeEndpoints("volume", {0.2, -0.1})}, {"delay", {{"attribute", "z"}}}});
  ASSERT_TRUE(b.model.active);
  EXPECT_EQ(b.model.gridShare, GridShare::kUntilDeparture);
  EXPECT_FALSE(b.model.reverseCurve);
  EXPECT_EQ(b.model.degree, 1);
  // Each representation's positions, placed independently: the intensity histogram is the
  // second in a row beside the volume, 1.1 squares along +x from the first.
  const AnimationSettings& animation = *b.scene.animation;
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(b.volume, b.tables.window, b.tables.splatLut, {});
  const anim::Histogram2d joint = anim::histogram2d(attributes, 256, 256);
  const anim::Histogram1d intensity = anim::histogram1d(attributes, DelayAttribute::kIntensity, 256);
  const std::vector<glm::dvec3> in2d =
      anim::localPositions(Representation::kHistogram2d, {.attributes = &attributes, .joint = &joint});
  const std::vector<glm::dvec3> in1d =
      anim::localPositions(Representation::kHistogramIntensity, {.attributes = &attributes, .intensity = &intensity});
  glm::dmat4 second = besideVolume(b.volume);
  second[3].x += 1.1 * second[0].x;
  const glm::dmat4 first = besideVolume(b.volume);
  EXPECT_EQ(placementOf(b.volume, animation, Representation::kHistogramIntensity), second);
  const std::vector<double> w = anim::weightState({0.2, -0.1}, animation.endpoints->polygon);
  ASSERT_EQ(b.model.records.size(), attributes.voxels.size());
  std::vector<std::size_t> attributeOf(12 * 10 * 8, SIZE_MAX);
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v) attributeOf[attributes.voxels[v].index] = v;
  for (std::size_t i = 0; i < b.model.records.size(); ++i) {
    const std::size_t v = attributeOf[b.model.splats.splats[i].voxel];
    ASSERT_NE(v, SIZE_MAX);
    const glm::dvec3 grid = glm::dvec3(attributes.voxels[v].grid) + 0.5;  // unit spacing, origin 0
    const glm::dvec3 expected = w[0] * grid + w[1] * glm::dvec3(first * glm::dvec4(in2d[v], 1.0)) +
                                w[2] * glm::dvec3(second * glm::dvec4(in1d[v], 1.0));
    EXPECT_EQ(toDouble(b.model.records[i].origin), grid) << i;
    EXPECT_LT(glm::length(toDouble(b.model.records[i].destination) - expected), 1e-6 * glm::length(expected)) << i;
  }
}

TEST(TransitionPlan, WeightStatesShareTheGridByWhichStateIsTheVolume) {
  const uint64_t total = build({{"delay", {{"attribute", "intensity"}}}}).model.records.size();
  {
    // Neither state is the volume's alone: every animated voxel is a splat at every t.
    const Built b = build({{"endpoints", threeEndpoints("histogram2d", "histogram_intensity")},
                           {"delay", {{"attribute", "intensity"}, {"value", 2}}}});
    EXPECT_EQ(b.model.gridShare, GridShare::kNever);
    for (const uint32_t k : {0u, kSteps / 3, kSteps}) {
      const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, k);
      EXPECT_EQ(frame.state.splats.first, 0u) << k;
      EXPECT_EQ(frame.state.splats.count, total) << k;
      // Arrived splats stay drawn, at the start of the list.
      EXPECT_EQ(frame.state.splatsAtDestination, k == 0        ? 0u
                                                 : k == kSteps ? total
                                                               : b.model.offsets[frame.state.arrived])
          << k;
      EXPECT_EQ(frame.state.raycastFirstLevel, frame.state.raycastEndLevel) << k;
      for (const double value : {0.0, 0.3, 0.7, 1.0}) EXPECT_FALSE(frame.keep.keeps(value, 0.0)) << k << " " << value;
    }
    const Built z = build({{"endpoints", threeEndpoints("histogram2d", {0, 0})}, {"delay", {{"attribute", "z"}}}});
    EXPECT_FALSE(transitionFrame(z.model, {12, 10, 8}, 0).keep.keeps(0.5, 0.0));
  }
  {
    // To the volume: as a reverse transition, in the grid once arrived.
    const Built b = build({{"endpoints", threeEndpoints({0, 0}, "volume")}, {"delay", {{"attribute", "intensity"}}}});
    EXPECT_EQ(b.model.gridShare, GridShare::kAfterArrival);
    EXPECT_FALSE(b.model.reverseCurve);
    const TransitionFrame start = transitionFrame(b.model, {12, 10, 8}, 0);
    EXPECT_EQ(start.state.splats.count, total);
    const TransitionFrame end = transitionFrame(b.model, {12, 10, 8}, kSteps);
    EXPECT_EQ(end.state.splats.count, 0u);
    EXPECT_EQ(start.state.splatsAtDestination + end.state.splatsAtDestination, 0u);
    EXPECT_TRUE(end.keep.keeps(0.5, 0.0));
  }
  // Both the volume's vertex: nothing moves, the volume stays.
  EXPECT_FALSE(build({{"endpoints", threeEndpoints("volume", "volume")}}).model.active);
}

TEST(TransitionPlan, WeightStatesRefuseCurvesAndFlatPolygons) {
  const auto errorOf = [](const json& animation) -> std::string {
    try {
      build(animation);
    } catch (const Error& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(errorOf({{"endpoints", threeEndpoints("volume", "histogram2d")}, {"degree", 2}}).find("animation.degree"),
            std::string::npos);
  json flat = threeEndpoints("volume", "histogram2d");
  flat["polygon"] = {{0, 0}, {1, 1}, {2, 2}};
  const std::string error = errorOf({{"endpoints", flat}});
  EXPECT_NE(error.find("animation.endpoints.polygon"), std::string::npos) << error;
  EXPECT_NE(error.find("degenerate triangle"), std::string::npos) << error;
}

namespace stacks {

// What makes two splats at rest the same splat (plan/splat_stacks.hpp), by brute force.
bool sameSplat(const Built& b, std::size_t i, std::size_t j) {
  const auto highlighted = [&](std::size_t r) {
    const uint32_t v = b.model.splats.splats[r].voxel;
    return b.model.highlight.at({int(v % 12), int(v / 12 % 10), int(v / 120)}) > 0.0;
  };
  return toDouble(b.model.records[i].destination) == toDouble(b.model.records[j].destination) &&
         b.model.splats.splats[i].windowed == b.model.splats.splats[j].windowed && highlighted(i) == highlighted(j);
}

// A transition between the volume and the 2D histogram, forward or reverse: 8-bit values and
// four gradient bins, so that voxels share bins and values.
json between(bool reverse, const json& delay) {
  json animation = {{"degree", 3}, {"delay", delay}, {"bins", {{"gradient", 4}}}};
  if (reverse) animation.update({{"from", "histogram2d"}, {"to", "volume"}});
  return animation;
}

const json kUnshaded8Bit = {{"shading", false}, {"volume", {{"type", "uint8"}}}};

}  // namespace stacks

TEST(TransitionPlan, SplatsAtRestStackByDestinationValueAndHighlight) {
  const json trajectories = {{"select", {{"sphere", {{"centre", {6, 5, 4}}, {"diameter", 6}}}}}, {"highlight", true}};
  for (const bool reverse : {false, true}) {
    json extra = stacks::kUnshaded8Bit;
    extra["trajectories"] = trajectories;
    const Built b = build(stacks::between(reverse, {{"attribute", "z"}, {"value", 2}}), extra);
    const SplatStacks& s = b.model.stacks;
    const std::size_t n = b.model.records.size();
    SCOPED_TRACE(reverse ? "reverse" : "forward");
    ASSERT_FALSE(s.empty());
    ASSERT_EQ(s.fromEnd, reverse);
    ASSERT_FALSE(b.model.highlight.empty());
    ASSERT_LT(s.records.size(), n / 2);
    ASSERT_EQ(s.memberOffsets.size(), s.records.size() + 1);
    ASSERT_EQ(s.members.size(), n);
    std::vector<int> seen(n, 0);
    for (std::size_t k = 0; k < s.records.size(); ++k) {
      const uint64_t first = s.memberOffsets[k], end = s.memberOffsets[k + 1];
      ASSERT_LT(first, end) << k;
      // The lead member is the one nearest the end at rest, and the leads run away from it.
      EXPECT_EQ(s.lead[k], reverse ? s.members[end - 1] : s.members[first]) << k;
      if (k > 0) {
        EXPECT_TRUE(reverse ? s.lead[k - 1] > s.lead[k] : s.lead[k - 1] < s.lead[k]) << k;
      }
      const std::size_t lead = s.lead[k];
      EXPECT_EQ(s.records[k].voxel, b.model.splats.splats[lead].voxel);
      EXPECT_EQ(s.records[k].windowed, b.model.splats.splats[lead].windowed);
      EXPECT_EQ(toDouble(s.records[k].destination), toDouble(b.model.records[lead].destination));
      for (uint64_t m = first; m < end; ++m) {
        if (m > first) {
          EXPECT_LT(s.members[m - 1], s.members[m]);
        }
        EXPECT_TRUE(stacks::sameSplat(b, lead, s.members[m])) << k;
        ++seen[s.members[m]];
      }
    }
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << i;
    // No two stacks hold the same splat; one place and value highlighted and not are two.
    bool highlightSplitsAStack = false;
    for (std::size_t k = 0; k < s.records.size(); ++k) {
      for (std::size_t j = k + 1; j < s.records.size(); ++j) {
        EXPECT_FALSE(stacks::sameSplat(b, s.lead[k], s.lead[j])) << k << " " << j;
        highlightSplitsAStack |= s.records[k].windowed == s.records[j].windowed &&
                                 toDouble(s.records[k].destination) == toDouble(s.records[j].destination);
      }
    }
    EXPECT_TRUE(highlightSplitsAStack);
  }
}

TEST(TransitionPlan, EachFrameStacksExactlyTheSplatsAtRest) {
  for (const bool reverse : {false, true}) {
    // Delayed by z, so that a stack's members (one bin, one value) depart at different times.
    const Built b = build(stacks::between(reverse, {{"attribute", "z"}, {"value", "optimal"}}), stacks::kUnshaded8Bit);
    const SplatStacks& s = b.model.stacks;
    const uint64_t n = b.model.records.size();
    SCOPED_TRACE(reverse ? "reverse" : "forward");
    ASSERT_FALSE(s.empty());
    // Every subinterval border (k at s_p and e_p, both roundings) and a sweep.
    std::vector<uint32_t> steps = {0, 1, kSteps - 1, kSteps};
    for (uint32_t i = 0; i <= 64; ++i) steps.push_back(uint32_t(uint64_t(i) * kSteps / 64));
    const int levels = b.model.settings.levels;
    const double d = b.model.settings.delay;
    for (int p = 0; p < levels; ++p) {
      const double start = d * p / ((d + 1) * (levels - 1)), end = start + 1.0 / (d + 1);
      for (const double border : {start, end}) {
        steps.push_back(uint32_t(std::min(std::floor(border * kSteps), double(kSteps))));
        steps.push_back(uint32_t(std::min(std::ceil(border * kSteps), double(kSteps))));
      }
    }
    bool someStackPartial = false;
    for (const uint32_t k : steps) {
      const TransitionFrame frame = transitionFrame(b.model, {12, 10, 8}, k);
      // At rest in the histogram, record by record: arrived forward, not departed in reverse.
      std::vector<bool> atRest(n);
      uint64_t restFirst = n, restEnd = 0;
      for (uint64_t r = 0; r < n; ++r) {
        const uint32_t position = b.model.records[r].position;
        atRest[r] = reverse ? position >= frame.state.departed : position < frame.state.arrived;
        if (atRest[r]) {
          restFirst = std::min(restFirst, r);
          restEnd = r + 1;
        }
      }
      const uint64_t restCount = restEnd > restFirst ? restEnd - restFirst : 0;
      if (restCount > 0) {
        EXPECT_EQ(frame.stacks.stacked.first, restFirst) << k;
        EXPECT_EQ(reverse ? restEnd : restFirst, reverse ? n : 0u) << k;
      }
      EXPECT_EQ(frame.stacks.stacked.count, restCount) << k;
      ASSERT_EQ(frame.stacks.members.size(), frame.stacks.stacks) << k;
      // Inside the drawn range.
      const anim::RecordRange drawn = frame.state.splats;
      EXPECT_TRUE(restCount == 0 || (restFirst >= drawn.first && restEnd <= drawn.first + drawn.count)) << k;
      uint64_t expectedStacks = 0, sum = 0;
      for (std::size_t j = 0; j < s.records.size(); ++j) {
        uint32_t members = 0;
        for (uint64_t m = s.memberOffsets[j]; m < s.memberOffsets[j + 1]; ++m) members += atRest[s.members[m]];
        if (members == 0) continue;
        ASSERT_EQ(j, expectedStacks) << k;  // the stacks drawn are a prefix
        ++expectedStacks;
        EXPECT_EQ(frame.stacks.members[j], members) << k << " " << j;
        someStackPartial |= members < s.memberOffsets[j + 1] - s.memberOffsets[j];
        sum += members;
      }
      EXPECT_EQ(frame.stacks.stacks, expectedStacks) << k;
      EXPECT_EQ(sum, restCount) << k;
    }
    EXPECT_TRUE(someStackPartial);
    EXPECT_EQ(transitionFrame(b.model, {12, 10, 8}, reverse ? 0 : kSteps).stacks.stacks, s.records.size());
    EXPECT_EQ(transitionFrame(b.model, {12, 10, 8}, reverse ? kSteps : 0).stacks.stacks, 0u);
  }
}

TEST(TransitionPlan, StacksOnlyWhereTheirMembersAreOneSplat) {
  const auto stacked = [](const json& animation, const json& extra) {
    json document = {
        {"volume", {{"generate", "blobs"}, {"size", {12, 10, 8}}}}, {"shading", false}, {"animation", animation}};
    document.merge_patch(extra);
    return stacksSplats(parseScene(document, "."));
  };
  const json none = json::object();
  EXPECT_TRUE(stacked({{"to", "histogram2d"}}, none));
  EXPECT_FALSE(stacked({{"to", "histogram2d"}}, {{"shading", true}}));  // members differ in their gradients
  EXPECT_FALSE(stacked({{"to", "histogram2d"}}, {{"splats", {{"stacks", false}}}}));
  EXPECT_FALSE(stacked({{"to", "histogram_intensity"}}, none));  // 1D bars: each voxel its own place
  EXPECT_TRUE(stacked({{"from", "histogram2d"}, {"to", "volume"}}, none));
  EXPECT_FALSE(stacked({{"from", "histogram_gradient"}, {"to", "volume"}}, none));
  EXPECT_FALSE(stacked({{"to", "histogram2d"}, {"frozen", true}}, none));
  EXPECT_FALSE(stacked(
      {{"endpoints",
        {{"representations", {"volume", "histogram2d", "histogram_intensity"}}, {"from", {0, 0}}, {"to", {1, 0}}}}},
      none));
  const Built shaded = build({{"delay", {{"attribute", "z"}}}}, {{"shading", true}});
  EXPECT_TRUE(shaded.model.active);
  EXPECT_TRUE(shaded.model.stacks.empty());
  EXPECT_EQ(transitionFrame(shaded.model, {12, 10, 8}, kSteps).stacks.stacks, 0u);
}

}  // namespace
}  // namespace voltra
