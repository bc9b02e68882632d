// Blend orders: two splats of different colours, one behind the other on screen, seen from
// both sides. Drawn unsorted (index order) the same one ends on top from either side (the
// thesis's artifact); sorted back to front, the front one shows each time, as the reference
// says. And the back-to-front order itself against a sort of the same keys.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "render/splat_order.hpp"
#include "support/geometry_reference.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

// A 2x1x1 ramp (windowed values 0.25 and 0.75), an opaque blue and an opaque red voxel,
// seen along x from +x or -x, each splat covering the image's centre.
nlohmann::json twoSplats(double eyeX, const char* blend) {
  return {{"volume", {{"generate", "ramp"}, {"size", {2, 1, 1}}}},
          {"render_mode", "splats"},
          {"splats", {{"kernel", "flat"}, {"blend", blend}, {"size", 4}}},
          {"transfer_function",
           {{"points",
             {{0.0, 0.0, 0.0, 1.0, 0.9}, {0.5, 0.0, 0.0, 1.0, 0.9}, {0.5, 1, 0, 0, 0.9}, {1.0, 1.0, 0.0, 0.0, 0.9}}}}},
          {"camera",
           {{"projection", "orthographic"},
            {"eye", {eyeX, 0.5, 0.5}},
            {"target", {1, 0.5, 0.5}},
            {"up", {0, 1, 0}},
            {"ortho_height", 4}}},
          {"image", {{"width", 16}, {"height", 16}, {"background", {0, 0, 0, 1}}}}};
}

glm::vec4 centre(const render::Frame& frame) {
  const std::size_t i = (std::size_t(frame.height / 2) * frame.width + frame.width / 2) * 4;
  return {frame.rgba[i], frame.rgba[i + 1], frame.rgba[i + 2], frame.rgba[i + 3]};
}

TEST_F(GpuTest, SortedSplatsShowTheFrontOneFromEitherSide) {
  for (const char* blend : {"unsorted", "sorted"}) {
    std::vector<glm::vec4> colours;
    for (double eyeX : {20.0, -18.0}) {
      TestScene test = buildScene(twoSplats(eyeX, blend));
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      const render::Frame frame = renderer.render();
      ASSERT_EQ(frame.splatsDrawn, 2u);
      colours.push_back(centre(frame));
      if (std::string(blend) == "sorted") {
        const std::string failure = checkImages(
            std::string("two_splats_sorted_") + (eyeX > 0 ? "px" : "nx"), frame,
            geometryReference(test.scene, test.volume.volume, devicePointRules(context())), 2.0 / 255.0, 0.5 / 255.0);
        EXPECT_TRUE(failure.empty()) << failure;
      }
    }
    // From +x the red voxel (x = 1) is in front, from -x the blue one (x = 0).
    if (std::string(blend) == "unsorted") {
      EXPECT_NEAR(colours[0].r, colours[1].r, 1e-6) << "unsorted: index order decides, whatever the view";
    } else {
      EXPECT_GT(colours[0].r, colours[0].b) << "sorted from +x: red in front";
      EXPECT_GT(colours[1].b, colours[1].r) << "sorted from -x: blue in front";
    }
  }
}

TEST(SplatOrder, IsBackToFrontWithTiesInIndexOrder) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> level(0, 50);
  std::vector<float> depths(5000);
  for (float& d : depths) d = float(level(random)) * 0.37f - 3.0f;  // ties, and negative depths
  depths[17] = 0.0f;
  depths[18] = -0.0f;
  std::vector<uint32_t> expected(depths.size());
  std::iota(expected.begin(), expected.end(), 0u);
  std::stable_sort(expected.begin(), expected.end(), [&](uint32_t a, uint32_t b) { return depths[a] > depths[b]; });
  const std::vector<uint32_t> order = render::backToFrontOrder(depths);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (depths[order[i]] != depths[expected[i]]) {
      FAIL() << "position " << i << ": depth " << depths[order[i]] << ", expected " << depths[expected[i]];
    }
  }
  // Ties keep index order (+0 and -0 differ in bits: only equal keys are ties).
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (std::bit_cast<uint32_t>(depths[order[i]]) == std::bit_cast<uint32_t>(depths[order[i - 1]])) {
      EXPECT_LT(order[i - 1], order[i]);
    }
  }
}

}  // namespace
}  // namespace voltra::test
