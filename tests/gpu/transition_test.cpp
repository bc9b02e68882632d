// Transitions drawn by the hybrid (docs/transitions.md): each animated voxel is drawn by
// exactly one of the raycaster (still in the grid) and the splats (on the way or arrived),
// decided once per frame on the host. Checked with one voxel per pixel, nearest
// reconstruction, flat 1-pixel splats and an orthographic axis view, where a splat at its
// own grid position covers exactly the pixel its voxel's ray would: frozen transitions
// (destinations = grid positions) must give the pure raycast at every t, and the splats
// drawn must be the brute-force count of departed voxels. Then the destination: a 2D
// histogram seen face-on at t = 1 covers exactly its non-empty bins; and the raycaster's
// share under an intensity delay is the CPU reference with the transfer function cut.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "anim/bezier.hpp"
#include "anim/histogram.hpp"
#include "anim/levels.hpp"
#include "anim/polygon_weights.hpp"
#include "anim/representation.hpp"
#include "anim/trajectory.hpp"
#include "anim/voxel_attributes.hpp"
#include "gpu/staging.hpp"
#include "plan/classification_tables.hpp"
#include "plan/transition_plan.hpp"
#include "reference/hash.hpp"
#include "reference/reference_renderer.hpp"
#include "render/line_pass.hpp"
#include "render/renderer.hpp"
#include "render/trajectory_lines.hpp"
#include "scene/placement.hpp"
#include "support/exact_split_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

constexpr uint32_t kSteps = 1u << 24;
__extension__ typedef unsigned __int128 Wide;  // products reach 2^24 * 2^24 * Q

render::Frame pureRaycast(gpu::Context& context, nlohmann::json document) {
  document.erase("splats");
  document.erase("animation");
  TestScene test = buildScene(document);
  render::Renderer renderer(context, test.scene, test.volume.volume);
  return renderer.render();
}

// The animated voxels' departure positions, by brute force: the voxels the splat table
// shows, binned by the attribute, positions counted from the lowest occupied bin.
std::vector<uint32_t> departurePositions(const TestScene& test) {
  const Scene& scene = test.scene;
  const Volume& volume = test.volume.volume;
  const ClassificationTables tables = bakeClassificationTables(scene, volume);
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(volume, tables.window, tables.splatLut, scene.animation->select);
  const DelayAttribute attribute = scene.animation->delay.attribute;
  std::vector<int> bins;
  for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
    switch (attribute) {
      case DelayAttribute::kX: bins.push_back(voxel.grid.x); break;
      case DelayAttribute::kY: bins.push_back(voxel.grid.y); break;
      case DelayAttribute::kZ: bins.push_back(voxel.grid.z); break;
      case DelayAttribute::kIntensity: {
        const int b = int(std::floor(voxel.intensity * scene.animation->intensityBins));
        bins.push_back(std::min(b, scene.animation->intensityBins - 1));
        break;
      }
      case DelayAttribute::kGradient: {
        const int b = int(std::floor(voxel.gradient / attributes.gradientMax * scene.animation->gradientBins));
        bins.push_back(std::min(b, scene.animation->gradientBins - 1));
        break;
      }
    }
  }
  const int lowest = *std::min_element(bins.begin(), bins.end());
  const int levels = *std::max_element(bins.begin(), bins.end()) - lowest + 1;
  std::vector<uint32_t> positions;
  for (const int b : bins) {
    const int level = b - lowest;
    positions.push_back(uint32_t(scene.animation->delay.order == DelayOrder::kAscending ? level : levels - 1 - level));
  }
  return positions;
}

// Splats a frame draws, by brute force from (5.14) in integers: position p has departed
// iff k (d + 1) (Q - 1) > d p 2^24 and arrived iff k (d + 1) (Q - 1) >= (d p + Q - 1) 2^24.
// Forward: the departed; reverse: those not yet arrived in the grid.
std::size_t expectedSplats(const std::vector<uint32_t>& positions, uint32_t k, uint64_t d, bool reverse) {
  const uint64_t q = *std::max_element(positions.begin(), positions.end()) + 1;
  std::size_t count = 0;
  for (const uint32_t p : positions) {
    const Wide x = Wide(k) * (d + 1) * (q - 1);
    const bool departed = q == 1 ? k > 0 : x > Wide(d) * p * kSteps;
    const bool arrived = q == 1 ? Wide(k) * (d + 1) >= kSteps : x >= (Wide(d) * p + q - 1) * kSteps;
    count += reverse ? !arrived : departed;
  }
  return count;
}

// Every subinterval border of Q levels with integer delay d (k at s_p and e_p, rounded both
// ways), and 0, 1, 2^-24, 1 - 2^-24.
std::vector<uint32_t> sweep(int levels, uint32_t d) {
  std::set<uint32_t> ks = {0, 1, kSteps / 2, kSteps - 1, kSteps};
  const double scale = double(d + 1) * double(levels - 1);
  for (int p = 0; p < levels; ++p) {
    for (const double border : {double(d) * p / scale, (double(d) * p + levels - 1) / scale}) {
      const double k = border * kSteps;
      for (const double r : {std::floor(k), std::floor(k) + 1.0})
        if (r >= 0.0 && r <= kSteps) ks.insert(uint32_t(r));
    }
  }
  return {ks.begin(), ks.end()};
}

TEST_F(GpuTest, TransitionAtTheStartIsThePureRaycast) {
  const render::Frame expected = pureRaycast(context(), exactSplitScene());
  for (const char* attribute : {"z", "intensity", "gradient"}) {
    nlohmann::json document = exactSplitScene();
    document["interpolation"] = "trilinear";
    document["animation"] = {{"to", "histogram2d"}, {"delay", {{"attribute", attribute}, {"value", "optimal"}}}};
    nlohmann::json pure = exactSplitScene();
    pure["interpolation"] = "trilinear";
    TestScene test = buildScene(document);
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::Frame frame = renderer.render();
    EXPECT_EQ(frame.splatsDrawn, 0u) << attribute;
    EXPECT_LE(maxDifference(frame, pureRaycast(context(), pure)), 1e-6) << attribute;
  }
  (void)expected;
}

// One frozen transition swept over every subinterval border: the image stays the pure
// raycast's, the splats drawn are the departed (or not yet arrived) voxels.
std::size_t checkFrozenSweep(gpu::Context& context, const nlohmann::json& document, const std::string& name) {
  const render::Frame expected = pureRaycast(context, document);
  TestScene test = buildScene(document);
  const std::vector<uint32_t> positions = departurePositions(test);
  const int levels = int(*std::max_element(positions.begin(), positions.end())) + 1;
  const bool reverse = test.scene.animation->reverse();
  render::Renderer renderer(context, test.scene, test.volume.volume);
  std::size_t splats = 0;
  for (const uint32_t k : sweep(levels, 2)) {
    renderer.setAnimationStep(k);
    const render::Frame frame = renderer.render();
    EXPECT_LE(maxDifference(frame, expected), 1e-6) << name << " k " << k;
    EXPECT_EQ(frame.splatsDrawn, expectedSplats(positions, k, 2, reverse)) << name << " k " << k;
    splats += frame.splatsDrawn;
  }
  return splats;
}

nlohmann::json frozenAnimation(const char* attribute, const char* order, bool reverse) {
  return {{"from", reverse ? "histogram2d" : "volume"},
          {"to", reverse ? "volume" : "histogram2d"},
          {"frozen", true},
          {"bins", {{"intensity", 8}, {"gradient", 8}}},
          {"delay", {{"attribute", attribute}, {"order", order}, {"value", 2}}}};
}

TEST_F(GpuTest, FrozenTransitionsDrawEveryVoxelExactlyOnce) {
  // A one-voxel-thick slab seen along z: each pixel holds one voxel, so whichever renderer
  // draws it, the pixel must not change.
  std::size_t splatsSeen = 0;
  for (const char* attribute : {"x", "y", "intensity", "gradient"}) {
    for (const bool reverse : {false, true}) {
      for (const char* order : {"ascending", "descending"}) {
        nlohmann::json document = exactSplitScene();
        document["volume"]["size"] = {8, 8, 1};
        document["camera"]["target"] = {4, 4, 0.5};
        document["animation"] = frozenAnimation(attribute, order, reverse);
        splatsSeen +=
            checkFrozenSweep(context(), document, std::string(attribute) + " " + order + (reverse ? " reverse" : ""));
      }
    }
  }
  EXPECT_GT(splatsSeen, 500u);
}

// A splat budget in flight: frozen on the slab above, one splat per pixel over a clear
// background, every voxel departed. The subset's voxels show their own pixel with the
// opacity of 1/f voxels, 1 - (1 - a)^(1/f), derived from the full frame's pixel (c a, a);
// the others' pixels are empty; the splats drawn are the subset's, counted by brute force.
TEST_F(GpuTest, ASplatBudgetInFlightDrawsItsSubsetStandingForTheRest) {
  nlohmann::json document = exactSplitScene();
  document["volume"]["size"] = {8, 8, 1};
  document["camera"]["target"] = {4, 4, 0.5};
  document["image"]["background"] = {0, 0, 0, 0};
  document["animation"] = frozenAnimation("x", "ascending", false);
  document["animation"]["delay"]["value"] = 0;
  TestScene full = buildScene(document);
  const ClassificationTables tables = bakeClassificationTables(full.scene, full.volume.volume);
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(full.volume.volume, tables.window, tables.splatLut, full.scene.animation->select);
  const std::size_t voxels = attributes.voxels.size();
  ASSERT_GT(voxels, 40u);
  const int budget = int(voxels / 3);
  document["splats"]["budget"] = budget;
  TestScene subset = buildScene(document);
  const double threshold = std::clamp(std::round(double(budget) / double(voxels) * kSteps), 1.0, kSteps - 1.0);
  const double exponent = kSteps / threshold;
  std::size_t kept = 0;
  for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
    const glm::ivec3 g = voxel.grid;
    kept += (reference::pcgHash(uint32_t(g.x + 8 * (g.y + 8 * g.z))) >> 8u) < threshold;
  }
  render::Renderer fullRenderer(context(), full.scene, full.volume.volume);
  render::Renderer subsetRenderer(context(), subset.scene, subset.volume.volume);
  fullRenderer.setAnimationStep(kSteps / 2);
  subsetRenderer.setAnimationStep(kSteps / 2);
  const render::Frame all = fullRenderer.render();
  const render::Frame some = subsetRenderer.render();
  ASSERT_EQ(all.splatsDrawn, voxels);
  EXPECT_EQ(some.splatsDrawn, kept);
  std::size_t shown = 0, emptied = 0;
  for (std::size_t p = 0; p < all.rgba.size() / 4; ++p) {
    const glm::dvec4 a(all.rgba[4 * p], all.rgba[4 * p + 1], all.rgba[4 * p + 2], all.rgba[4 * p + 3]);
    const glm::dvec4 s(some.rgba[4 * p], some.rgba[4 * p + 1], some.rgba[4 * p + 2], some.rgba[4 * p + 3]);
    if (!(a.a > 0.0)) continue;
    if (s == glm::dvec4(0.0)) {
      ++emptied;
      continue;
    }
    const double alpha = 1.0 - std::pow(1.0 - a.a, exponent);
    const glm::dvec4 expected(glm::dvec3(a) / a.a * alpha, alpha);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(s[c], expected[c], 2e-6) << "pixel " << p << " channel " << c;
    ++shown;
  }
  EXPECT_EQ(shown, kept);
  EXPECT_EQ(shown + emptied, voxels);
}

TEST_F(GpuTest, FrozenSelectionsDrawEveryVoxelExactlyOnce) {
  // animation.select's sphere, box and window on the slab: the selected voxels leave, the
  // others stay in the raycast (the split tests the selection's mask, and with a delay by x
  // or y the sample's coordinate, not a crop), and every pixel keeps its colour.
  const nlohmann::json sphere = {{"sphere", {{"centre", {4, 4, 0.5}}, {"diameter", 5}}}};
  const nlohmann::json box = {{"box", {{"min", {1, 2, 0}}, {"max", {5.5, 6, 1}}}}};
  const nlohmann::json window = {{"window", {0.25, 0.75}}};
  struct Case {
    const char* name;
    nlohmann::json select;
    const char* attribute;
  };
  std::size_t splatsSeen = 0;
  for (const Case& c : {Case{"sphere", sphere, "x"}, Case{"sphere", sphere, "intensity"}, Case{"box", box, "y"},
                        Case{"box", box, "gradient"}, Case{"window", window, "x"},
                        Case{"sphere and window", {{"sphere", sphere["sphere"]}, {"window", window["window"]}}, "y"}}) {
    for (const bool reverse : {false, true}) {
      nlohmann::json document = exactSplitScene();
      document["volume"]["size"] = {8, 8, 1};
      document["camera"]["target"] = {4, 4, 0.5};
      document["animation"] = frozenAnimation(c.attribute, "ascending", reverse);
      document["animation"]["select"] = c.select;
      const std::size_t splats = checkFrozenSweep(
          context(), document, std::string(c.name) + " by " + c.attribute + (reverse ? " reverse" : ""));
      EXPECT_GT(splats, 0u) << c.name << " by " << c.attribute;
      splatsSeen += splats;
    }
  }
  EXPECT_GT(splatsSeen, 300u);
}

TEST_F(GpuTest, FrozenDepthDelaysDrawEveryVoxelExactlyOnce) {
  // A cube seen along z, delayed by z: the splats of a pixel lie behind (or in front of)
  // all its raycast samples, and are drawn back to front when the eye looks against the
  // departure order (unsorted splats blend in list order).
  std::size_t splatsSeen = 0;
  for (const bool reverse : {false, true}) {
    for (const char* order : {"ascending", "descending"}) {
      nlohmann::json document = exactSplitScene();
      if (std::string(order) == "descending") document["camera"]["eye"] = {4, 4, -22};
      document["animation"] = frozenAnimation("z", order, reverse);
      splatsSeen += checkFrozenSweep(context(), document, std::string("z ") + order + (reverse ? " reverse" : ""));
    }
  }
  EXPECT_GT(splatsSeen, 1000u);
}

TEST_F(GpuTest, TransitionDrawsTheDepartedCountAtEveryBorder) {
  for (const char* attribute : {"z", "intensity"}) {
    for (const uint32_t d : {0u, 1u, 5u}) {
      nlohmann::json document = exactSplitScene();
      document["animation"] = {{"to", "histogram_intensity"},
                               {"degree", 3},
                               {"bins", {{"intensity", 6}}},
                               {"delay", {{"attribute", attribute}, {"value", d}}}};
      TestScene test = buildScene(document);
      const std::vector<uint32_t> positions = departurePositions(test);
      const int levels = int(*std::max_element(positions.begin(), positions.end())) + 1;
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      for (const uint32_t k : sweep(levels, d)) {
        renderer.setAnimationStep(k);
        const render::Frame frame = renderer.render();
        EXPECT_EQ(frame.splatsDrawn, expectedSplats(positions, k, d, false)) << attribute << " d " << d << " k " << k;
        for (const float v : frame.rgba) ASSERT_TRUE(std::isfinite(v)) << attribute << " d " << d << " k " << k;
      }
    }
  }
}

TEST_F(GpuTest, HistogramSeenFaceOnAtTheEndCoversItsNonEmptyBins) {
  // The volume spans [0, 8]^3; its 2D histogram's square (side 8) stands beside it at
  // x in [8.8, 16.8], y in [0, 8], z = 4. Seen face-on with one pixel per bin.
  nlohmann::json document = exactSplitScene();
  document["animation"] = {{"to", "histogram2d"}, {"t", 1.0}, {"bins", {{"intensity", 8}, {"gradient", 8}}}};
  document["camera"] = {{"projection", "orthographic"},
                        {"eye", {12.8, 4, 30}},
                        {"target", {12.8, 4, 4}},
                        {"up", {0, 1, 0}},
                        {"ortho_height", 8}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();

  const ClassificationTables tables = bakeClassificationTables(test.scene, test.volume.volume);
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(test.volume.volume, tables.window, tables.splatLut, {});
  std::set<std::pair<int, int>> bins;  // (intensity bin, gradient bin), by brute force
  for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
    const int i = std::min(int(std::floor(voxel.intensity * 8)), 7);
    const int g =
        attributes.gradientMax > 0 ? std::min(int(std::floor(voxel.gradient / attributes.gradientMax * 8)), 7) : 0;
    bins.insert({i, g});
  }
  ASSERT_GT(bins.size(), 3u);
  EXPECT_EQ(frame.splatsDrawn, attributes.voxels.size());
  std::set<std::pair<int, int>> covered;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::size_t i = (std::size_t(y) * 8 + x) * 4;
      // Covered: brighter than the black background.
      if (frame.rgba[i] + frame.rgba[i + 1] + frame.rgba[i + 2] > 0.0f) covered.insert({x, 7 - y});
    }
  }
  EXPECT_EQ(covered, bins);
}

// Flat 1-pixel splats whose CPU positions are `centres` (pixel coordinates): the pixel under
// each is covered (positions within 1e-4 of a pixel border may round either way), more than
// 100 are checked, and no pixel is covered farther than 1.5 pixels from every one.
void expectSplatsAt(const render::Frame& frame, const std::vector<glm::dvec2>& centres) {
  const int width = frame.width, height = frame.height;
  const auto covered = [&](int x, int y) {
    const std::size_t i = (std::size_t(y) * width + x) * 4;
    return frame.rgba[i] + frame.rgba[i + 1] + frame.rgba[i + 2] > 0.0f;
  };
  int checked = 0;
  for (const glm::dvec2 p : centres) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    if (x < 0 || y < 0 || x >= width || y >= height || std::abs(p.x - std::round(p.x)) < 1e-4 ||
        std::abs(p.y - std::round(p.y)) < 1e-4)
      continue;
    EXPECT_TRUE(covered(x, y)) << "splat at pixel (" << p.x << ", " << p.y << ")";
    ++checked;
  }
  EXPECT_GT(checked, 100);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!covered(x, y)) continue;
      double nearest = 1e30;
      for (const glm::dvec2 p : centres) nearest = std::min(nearest, glm::length(glm::dvec2(x + 0.5, y + 0.5) - p));
      EXPECT_LE(nearest, 1.5) << "pixel (" << x << ", " << y << ") covered far from every splat";
    }
  }
}

TEST_F(GpuTest, SplatsInFlightSitOnTheirCurves) {
  // Degree 3 to the 2D histogram, no delay: at t every voxel is at t on its curve. Seen along
  // -z over the volume and the histogram at two pixels per world unit, flat 2-pixel splats:
  // the pixel under each voxel's CPU position is covered, and nothing is covered far from them.
  nlohmann::json document = exactSplitScene();
  document["animation"] = {
      {"to", "histogram2d"}, {"degree", 3}, {"t", 0.3}, {"bins", {{"intensity", 8}, {"gradient", 8}}}};
  document["camera"] = {{"projection", "orthographic"},
                        {"eye", {8.4, 4, 40}},
                        {"target", {8.4, 4, 4}},
                        {"up", {0, 1, 0}},
                        {"ortho_height", 10}};
  document["image"] = {{"width", 40}, {"height", 20}, {"background", {0, 0, 0, 1}}};
  TestScene test = buildScene(document);
  const Volume& volume = test.volume.volume;
  render::Renderer renderer(context(), test.scene, volume);
  const render::Frame frame = renderer.render();

  const ClassificationTables tables = bakeClassificationTables(test.scene, volume);
  const anim::VoxelAttributes attributes = anim::computeVoxelAttributes(volume, tables.window, tables.splatLut, {});
  const anim::Histogram2d joint = anim::histogram2d(attributes, 8, 8);
  const std::vector<glm::dvec3> local =
      anim::localPositions(Representation::kHistogram2d, {.attributes = &attributes, .joint = &joint});
  const glm::dmat4 placement = placementOf(volume, *test.scene.animation, Representation::kHistogram2d);
  const double u = double(test.scene.animation->k) / kSteps;
  ASSERT_EQ(frame.splatsDrawn, attributes.voxels.size());
  // World (x, y) -> pixel: 40 x 20 pixels over x in [-1.6, 18.4], y in [-1, 9], rows downward.
  const auto pixelOf = [](glm::dvec3 p) { return glm::dvec2(2.0 * (p.x + 1.6), 2.0 * (9.0 - p.y)); };
  std::vector<glm::dvec2> centres;
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
    const glm::dvec3 grid = glm::dvec3(attributes.voxels[v].grid) + 0.5;
    const anim::ControlPolygon polygon = anim::controlPolygon(grid, local[v], placement, glm::dvec3(4.0),
                                                              {.degree = 3, .lift = 1.0, .outward = 1.0}, false);
    centres.push_back(pixelOf(anim::deCasteljau<double>(polygon.points, 3, u).position));
  }
  expectSplatsAt(frame, centres);
}

// Weight states over three endpoints (D8): each splat on the straight line between its two
// blended positions Σ λ_A,i X_i and Σ λ_B,i X_i, at its t_a; with neither state the volume's
// alone, every voxel is a splat and the raycaster draws none. Seen along -z over the volume
// and both histograms (the second beside the first), flat 1-pixel splats at 2 pixels per
// world unit: the pixel under each CPU position is covered, and nothing far from them.
TEST_F(GpuTest, ThreeEndpointWeightStatesDrawSplatsOnTheirBlendedLines) {
  struct Case {
    nlohmann::json from, to;
    double t;
  };
  for (const Case& c : {Case{"volume", {0.1, -0.2}, 0.3}, Case{"histogram2d", "histogram_intensity", 0.5}}) {
    nlohmann::json document = exactSplitScene();
    document["animation"] = {
        {"endpoints",
         {{"representations", {"volume", "histogram2d", "histogram_intensity"}}, {"from", c.from}, {"to", c.to}}},
        {"t", c.t},
        {"bins", {{"intensity", 8}, {"gradient", 8}}}};
    document["camera"] = {{"projection", "orthographic"},
                          {"eye", {12.4, 4, 40}},
                          {"target", {12.4, 4, 4}},
                          {"up", {0, 1, 0}},
                          {"ortho_height", 10}};
    document["image"] = {{"width", 56}, {"height", 20}, {"background", {0, 0, 0, 1}}};
    TestScene test = buildScene(document);
    const Volume& volume = test.volume.volume;
    render::Renderer renderer(context(), test.scene, volume);
    const render::Frame frame = renderer.render();

    const AnimationSettings& animation = *test.scene.animation;
    const ClassificationTables tables = bakeClassificationTables(test.scene, volume);
    const anim::VoxelAttributes attributes = anim::computeVoxelAttributes(volume, tables.window, tables.splatLut, {});
    const anim::Histogram2d joint = anim::histogram2d(attributes, 8, 8);
    const anim::Histogram1d intensity = anim::histogram1d(attributes, DelayAttribute::kIntensity, 8);
    const std::vector<glm::dvec3> in2d =
        anim::localPositions(Representation::kHistogram2d, {.attributes = &attributes, .joint = &joint});
    const std::vector<glm::dvec3> in1d =
        anim::localPositions(Representation::kHistogramIntensity, {.attributes = &attributes, .intensity = &intensity});
    // Beside the volume (x from 8.8), the second histogram 1.1 squares further.
    const glm::dmat4 first = placementOf(volume, animation, Representation::kHistogram2d);
    glm::dmat4 second = first;
    second[3].x += 1.1 * 8.0;
    const auto weightsOf = [&](const nlohmann::json& point) {
      const std::vector<glm::dvec2>& polygon = animation.endpoints->polygon;
      if (point.is_string()) {
        std::vector<double> unit(3, 0.0);
        unit[point == "volume" ? 0 : point == "histogram2d" ? 1 : 2] = 1.0;
        return unit;
      }
      return anim::weightState({point[0].get<double>(), point[1].get<double>()}, polygon);
    };
    const std::vector<double> wa = weightsOf(c.from), wb = weightsOf(c.to);
    EXPECT_EQ(frame.splatsDrawn, attributes.voxels.size());  // no delay: all have left at t > 0
    const auto pixelOf = [](glm::dvec3 p) { return glm::dvec2(2.0 * (p.x + 1.6), 2.0 * (9.0 - p.y)); };
    std::vector<glm::dvec2> centres;
    for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
      const glm::dvec3 x[3] = {glm::dvec3(attributes.voxels[v].grid) + 0.5,
                               glm::dvec3(first * glm::dvec4(in2d[v], 1.0)),
                               glm::dvec3(second * glm::dvec4(in1d[v], 1.0))};
      glm::dvec3 a(0.0), b(0.0);
      for (int i = 0; i < 3; ++i) {
        a += wa[i] * x[i];
        b += wb[i] * x[i];
      }
      centres.push_back(pixelOf((1.0 - c.t) * a + c.t * b));
    }
    expectSplatsAt(frame, centres);
  }
}

// The neighbourhood's trajectories as the device writes them (render/trajectory_lines.hpp):
// every segment's ends on the CPU's double curve (anim::controlPolygon, deCasteljau<double>)
// within float rounding, its tangent the unit chord, its colour the line's; the vertices
// before `firstVertex` are left alone. Forward degree 3 and reverse degree 2.
TEST_F(GpuTest, TrajectoryLinesWrittenOnTheDeviceAreTheCpuCurves) {
  for (const bool reverse : {false, true}) {
    nlohmann::json document = exactSplitScene();
    document["animation"] = {{"degree", reverse ? 2 : 3},
                             {"bins", {{"intensity", 8}, {"gradient", 8}}},
                             {"delay", {{"attribute", "intensity"}, {"value", 2}}}};
    if (reverse) {
      document["animation"]["from"] = "histogram2d";
      document["animation"]["to"] = "volume";
    }
    document["trajectories"] = {
        {"select", {{"sphere", {{"centre", {4, 4, 4}}, {"diameter", 5}}}}}, {"max_lines", 20}, {"segments", 12}};
    TestScene test = buildScene(document);
    const Volume& volume = test.volume.volume;
    const ClassificationTables tables = bakeClassificationTables(test.scene, volume);
    const TransitionModel model = buildTransition(test.scene, volume, tables);
    ASSERT_EQ(model.trajectories.sources.size(), 20u);

    constexpr uint32_t kFirst = 6;
    const uint32_t count = render::trajectoryVertexCount(model);
    ASSERT_EQ(count, 20u * 12u * 2u);
    gpu::CommandSubmitter submitter(context());
    const gpu::Buffer buffer(context(), (kFirst + count) * sizeof(render::LineVertex),
                             vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferSrc |
                                 vk::BufferUsageFlagBits::eTransferDst,
                             gpu::MemoryUsage::kDeviceLocal, "trajectory test vertices");
    const std::vector<std::byte> zeros(buffer.size(), std::byte{0});
    gpu::uploadBuffer(context(), submitter, buffer, zeros, gpu::access::kTransferRead);
    render::writeTrajectoryLines(context(), submitter, model, buffer, kFirst);
    const std::vector<std::byte> bytes = gpu::readBuffer(context(), submitter, buffer, gpu::access::kTransferRead);
    std::vector<render::LineVertex> vertices(kFirst + count);
    std::memcpy(vertices.data(), bytes.data(), vertices.size() * sizeof(render::LineVertex));
    for (uint32_t i = 0; i < kFirst; ++i) EXPECT_EQ(vertices[i].color, glm::vec4(0.0f)) << i;

    // The CPU's curves, from the histogram positions placed independently of the model.
    const AnimationSettings& animation = *test.scene.animation;
    const anim::VoxelAttributes attributes = anim::computeVoxelAttributes(volume, tables.window, tables.splatLut, {});
    const anim::Histogram2d joint = anim::histogram2d(attributes, 8, 8);
    const std::vector<glm::dvec3> local =
        anim::localPositions(Representation::kHistogram2d, {.attributes = &attributes, .joint = &joint});
    std::map<uint32_t, std::size_t> attributeOf;
    for (std::size_t v = 0; v < attributes.voxels.size(); ++v) attributeOf[attributes.voxels[v].index] = v;
    const glm::dmat4 placement = placementOf(volume, animation, Representation::kHistogram2d);
    const anim::TrajectoryShape shape{.degree = animation.degree, .lift = 1.0, .outward = 1.0};
    std::size_t line = 0;
    for (std::size_t i = 0; i < model.splats.splats.size() && line < 20; ++i) {
      const std::size_t v = attributeOf.at(model.splats.splats[i].voxel);
      const glm::dvec3 grid = glm::dvec3(attributes.voxels[v].grid) + 0.5;
      if (glm::length(grid - glm::dvec3(4.0)) > 2.5) continue;
      const anim::ControlPolygon polygon =
          anim::controlPolygon(grid, local[v], placement, glm::dvec3(4.0), shape, reverse);
      for (int s = 0; s < 12; ++s) {
        const glm::dvec3 a = anim::deCasteljau<double>(polygon.points, polygon.degree, s / 12.0).position;
        const glm::dvec3 b = anim::deCasteljau<double>(polygon.points, polygon.degree, (s + 1) / 12.0).position;
        const render::LineVertex& first = vertices[kFirst + (line * 12 + s) * 2];
        const render::LineVertex& second = vertices[kFirst + (line * 12 + s) * 2 + 1];
        const double scale = 1e-5 * (1.0 + glm::length(a) + glm::length(b));
        EXPECT_LT(glm::length(glm::dvec3(first.position) - a), scale) << line << " " << s;
        EXPECT_LT(glm::length(glm::dvec3(second.position) - b), scale) << line << " " << s;
        EXPECT_LT(glm::length(glm::dvec3(first.tangent) - glm::normalize(b - a)), 1e-3) << line << " " << s;
        EXPECT_EQ(first.tangent, second.tangent);
        EXPECT_EQ(first.color, model.trajectories.sources[line].color);
      }
      ++line;
    }
    EXPECT_EQ(line, 20u);
  }
}

// The transfer function's opacity cut to zero below w (a jump there, evaluated exactly).
nlohmann::json cutBelow(const nlohmann::json& points, double w) {
  nlohmann::json cut = nlohmann::json::array();
  cut.push_back({0.0, 0, 0, 0, 0});
  cut.push_back({w, 0, 0, 0, 0});
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double w0 = points[i][0], w1 = points[i + 1][0];
    if (w >= w0 && w < w1) {
      const double u = (w - w0) / (w1 - w0);
      nlohmann::json at = {w};
      for (int c = 1; c < 5; ++c) at.push_back((1 - u) * double(points[i][c]) + u * double(points[i + 1][c]));
      cut.push_back(at);
    }
    if (double(points[i + 1][0]) > w) cut.push_back(points[i + 1]);
  }
  return cut;
}

// A new transfer function animates other voxels, so the neighbourhood's trajectories are
// rebuilt with the transition model: the lines drawn are the new neighbourhood's (counted
// here from the voxels the new table shows inside the sphere), the buffer grows when they
// outnumber the old ones, and the frame equals a renderer built with that function.
TEST_F(GpuTest, TrajectoriesFollowANewTransferFunction) {
  const nlohmann::json points = exactSplitScene()["transfer_function"]["points"];
  nlohmann::json document = exactSplitScene();
  document["transfer_function"] = {{"points", cutBelow(points, 0.55)}};
  document["animation"] = {{"degree", 3}, {"t", 0.5}, {"bins", {{"intensity", 8}, {"gradient", 8}}}};
  document["trajectories"] = {
      {"select", {{"sphere", {{"centre", {4, 4, 4}}, {"diameter", 5}}}}}, {"max_lines", 20}, {"segments", 12}};
  document["camera"] = {{"projection", "orthographic"},
                        {"eye", {10, 4, 40}},
                        {"target", {10, 4, 4}},
                        {"up", {0, 1, 0}},
                        {"ortho_height", 16}};
  document["image"] = {{"width", 40}, {"height", 32}, {"background", {0, 0, 0, 1}}};
  TestScene cut = buildScene(document);
  nlohmann::json full = document;
  full["transfer_function"] = {{"points", points}};
  TestScene expected = buildScene(full);
  const auto linesOf = [&](const TestScene& test) {
    const ClassificationTables tables = bakeClassificationTables(test.scene, test.volume.volume);
    const anim::VoxelAttributes attributes =
        anim::computeVoxelAttributes(test.volume.volume, tables.window, tables.splatLut, {});
    std::size_t inside = 0;
    for (const anim::AnimatedVoxel& voxel : attributes.voxels)
      inside += glm::length(glm::dvec3(voxel.grid) + 0.5 - glm::dvec3(4.0)) <= 2.5;
    return std::min<std::size_t>(inside, 20) * 12;
  };
  const std::size_t fewer = linesOf(cut), more = linesOf(expected);
  ASSERT_GT(fewer, 0u);
  ASSERT_LT(fewer, more);

  render::Renderer renderer(context(), cut.scene, cut.volume.volume);
  EXPECT_EQ(renderer.render().linesDrawn, fewer);
  renderer.setTransferFunction(expected.scene.transferFunction);
  const render::Frame changed = renderer.render();
  EXPECT_EQ(changed.linesDrawn, more);
  render::Renderer fresh(context(), expected.scene, expected.volume.volume);
  const render::Frame reference = fresh.render();
  EXPECT_EQ(reference.linesDrawn, more);
  EXPECT_LE(maxDifference(changed, reference), 1e-6);
  nlohmann::json bare = full;
  bare.erase("trajectories");
  TestScene withoutLines = buildScene(bare);
  render::Renderer plain(context(), withoutLines.scene, withoutLines.volume.volume);
  EXPECT_GT(maxDifference(changed, plain.render()), 0.05);  // the lines are in the image
  renderer.setTransferFunction(cut.scene.transferFunction);
  EXPECT_EQ(renderer.render().linesDrawn, fewer);
}

TEST_F(GpuTest, IntensityDelayKeepsTheLevelsAtAndAboveTheThresholdInTheRaycast) {
  // The histogram far off to the side, so that the frame shows the raycaster's share: at a
  // border between subintervals (d = Q - 1, no overlap) no level is on its way.
  nlohmann::json document = exactSplitScene();
  document["interpolation"] = "trilinear";
  document["transfer_evaluation"] = "exact";
  document["image"] = {{"width", 48}, {"height", 48}, {"background", {0, 0, 0, 1}}};
  document["camera"] = {{"eye", {9, 7, 24}}, {"target", {4, 4, 4}}, {"fov_deg", 30}};
  const int bins = 5;
  const nlohmann::json far = {1, 0, 0, 1000, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // rows
  document["animation"] = {{"to", "histogram_intensity"},
                           {"bins", {{"intensity", bins}}},
                           {"representations", {{"histogram_intensity", {{"placement", {{"matrix", far}}}}}}},
                           {"delay", {{"attribute", "intensity"}, {"value", "optimal"}}}};
  TestScene test = buildScene(document);
  // Levels by brute force: windowed values of the animated voxels per bin.
  const ClassificationTables tables = bakeClassificationTables(test.scene, test.volume.volume);
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(test.volume.volume, tables.window, tables.splatLut, {});
  std::map<int, std::pair<double, double>> ranges;
  for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
    const int b = std::min(int(std::floor(voxel.intensity * bins)), bins - 1);
    auto [it, fresh] = ranges.try_emplace(b, voxel.intensity, voxel.intensity);
    it->second = {std::min(it->second.first, voxel.intensity), std::max(it->second.second, voxel.intensity)};
  }
  const int lowest = ranges.begin()->first, levels = ranges.rbegin()->first - lowest + 1;
  ASSERT_GE(levels, 3);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  int compared = 0;
  for (int departed = 1; departed < levels; ++departed) {
    if (!ranges.count(lowest + departed)) continue;
    // d = Q - 1: level p leaves after t = p / Q and arrives at (p + 1) / Q; one step before
    // p / Q, level p - 1 is a hair from the far histogram, off the image.
    const uint32_t k = uint32_t(std::floor(double(departed) / levels * double(kSteps)));
    renderer.setAnimationStep(k);
    const render::Frame frame = renderer.render();
    ASSERT_EQ(frame.splatsDrawn, [&] {
      std::size_t n = 0;
      for (const anim::AnimatedVoxel& voxel : attributes.voxels)
        n += std::min(int(std::floor(voxel.intensity * bins)), bins - 1) - lowest < departed;
      return n;
    }()) << departed;
    double below = -1.0;
    for (const auto& [b, range] : ranges)
      if (b - lowest < departed) below = std::max(below, range.second);
    const double threshold = 0.5 * (below + ranges.at(lowest + departed).first);
    nlohmann::json cutDocument = document;
    cutDocument.erase("animation");
    cutDocument.erase("splats");
    cutDocument["transfer_function"]["points"] = cutBelow(document["transfer_function"]["points"], threshold);
    const TestScene cut = buildScene(cutDocument);
    const reference::ReferenceImage expected = reference::renderReference(cut.scene, cut.volume.volume);
    const std::string failure =
        checkImages("transition_intensity_cut_" + std::to_string(departed), frame, expected, 2.0 / 255.0, 0.5 / 255.0);
    EXPECT_TRUE(failure.empty()) << "levels departed " << departed << ": " << failure;
    ++compared;
  }
  EXPECT_GE(compared, 2);
}

TEST_F(GpuTest, TransitionsStayFiniteAtTheExtremes) {
  // The largest delay the 2^24 steps allow, t one step from either end, a single visible
  // voxel, and a selection that holds nothing (the volume stays in the grid).
  const render::Frame still = pureRaycast(context(), exactSplitScene());
  nlohmann::json document = exactSplitScene();
  document["animation"] = {{"to", "histogram2d"}, {"degree", 2}, {"delay", {{"attribute", "z"}, {"value", 8388607}}}};
  TestScene huge = buildScene(document);
  render::Renderer renderer(context(), huge.scene, huge.volume.volume);
  for (const uint32_t k : {1u, kSteps - 1, kSteps}) {
    renderer.setAnimationStep(k);
    const render::Frame frame = renderer.render();
    for (const float v : frame.rgba) ASSERT_TRUE(std::isfinite(v)) << k;
  }
  document["animation"]["select"] = {{"window", {5, 6}}};  // the blobs' values lie in [0, 1]
  document["animation"]["delay"]["attribute"] = "intensity";
  TestScene empty = buildScene(document);
  render::Renderer emptyRenderer(context(), empty.scene, empty.volume.volume);
  emptyRenderer.setAnimationStep(kSteps / 2);
  const render::Frame frame = emptyRenderer.render();
  EXPECT_EQ(frame.splatsDrawn, 0u);
  EXPECT_LE(maxDifference(frame, still), 1e-6);
}

}  // namespace
}  // namespace voltra::test
