// The GPU raycaster (and the CPU reference) against closed forms, where there is no
// shared code to hide a shared mistake:
//  - a constant medium of length L gives colour (1 - (1 - alpha)^L), for any step;
//  - an orthographic MIP down -z with one pixel per voxel is the max of each column;
//  - additive and average integrate exactly on piecewise-linear data;
//  - early termination stops where the closed form says;
//  - a first-hit isosurface on a linear ramp lies where the ramp crosses the iso value.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

// Constant medium, 8 x 8 x `depth` voxels, viewed orthographically down -z, one pixel per
// voxel column, so every ray runs the full depth.
json constantMedium(double depthVoxels, double spacingZ, double step) {
  return {
      {"volume",
       {{"generate", "constant"},
        {"size", {8, 8, int(depthVoxels)}},
        {"value", 1.0},
        {"spacing", {1.0, 1.0, spacingZ}}}},
      {"window", {0.0, 1.0}},
      {"step", step},
      {"early_termination", false},
      {"transfer_function", {{"points", {{0.0, 0.8, 0.4, 0.2, 0.3}, {1.0, 0.8, 0.4, 0.2, 0.3}}}}},
      {"camera", {{"projection", "orthographic"}, {"eye", {4, 4, 1000}}, {"target", {4, 4, 0}}, {"ortho_height", 8}}},
      {"image", {{"width", 8}, {"height", 8}, {"background", {0, 0, 0, 1}}}}};
}

class ConstantMedium : public GpuTest, public ::testing::WithParamInterface<double> {};

TEST_P(ConstantMedium, GivesTheClosedFormForAnyStep) {
  const double step = GetParam();
  for (const char* classification : {"post", "preintegrated"})
    for (double spacingZ : {1.0, 1.3}) {
      json document = constantMedium(12, spacingZ, step);
      document["classification"] = classification;
      TestScene test = buildScene(document);
      render::Renderer renderer(context(), test.scene, test.volume.volume);
      const render::Frame frame = renderer.render();
      const reference::ReferenceImage reference = reference::renderReference(test.scene, test.volume.volume);
      const double length = 12 * spacingZ;  // voxel units: the voxel unit is the x spacing, 1
      const double expected = 1.0 - std::pow(1.0 - 0.3, length);
      for (int i = 0; i < 64; ++i) {
        const double color[3] = {0.8, 0.4, 0.2};
        for (int c = 0; c < 3; ++c) {
          // float32 compositing of up to 62 steps: a few ulp per step.
          ASSERT_NEAR(frame.rgba[4 * i + c], color[c] * expected, 2e-6)
              << classification << " step " << step << " pixel " << i;
          // The reference reads the same float32 table: its opacity carries float rounding.
          ASSERT_NEAR(reference.rgba[i][c], color[c] * expected, 1e-7);
        }
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Steps, ConstantMedium, ::testing::Values(1.0, 0.5, 0.25, 0.7));

// Pre-integration exists for transfer functions with features thinner than a step: a
// spike of opacity 0.01 wide, crossed by a ramp at step 2. Post-classification at that
// step lands between the spike's values or on them depending on the sample; the table
// integrates the spike for every slab that crosses it.
TEST_F(GpuTest, PreintegrationResolvesFeaturesThinnerThanAStep) {
  auto scene = [](const char* classification, double step) {
    return json{
        {"volume", {{"generate", "ramp"}, {"size", {64, 8, 8}}}},
        {"window", {0, 1}},
        {"step", step},
        {"classification", classification},
        {"early_termination", false},
        {"transfer_function",
         {{"points",
           {{0.0, 1, 1, 1, 0}, {0.495, 1, 1, 1, 0}, {0.5, 1, 0.5, 0.2, 0.9}, {0.505, 1, 1, 1, 0}, {1.0, 1, 1, 1, 0}}}}},
        {"camera",
         {{"projection", "orthographic"}, {"eye", {100, 4.2, 4.3}}, {"target", {0, 4.2, 4.3}}, {"ortho_height", 6}}},
        {"image", {{"width", 8}, {"height", 8}}}};
  };
  TestScene converged = buildScene(scene("post", 1.0 / 64));
  const reference::ReferenceImage truth = reference::renderReference(converged.scene, converged.volume.volume);
  auto error = [&](const char* classification) {
    TestScene test = buildScene(scene(classification, 2.0));
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const render::Frame frame = renderer.render();
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.rgba.size(); ++i)
      worst = std::max(worst, std::abs(frame.rgba[4 * i] - truth.rgba[i].r));
    return worst;
  };
  const double post = error("post");
  const double preintegrated = error("preintegrated");
  EXPECT_GT(post, 0.05) << "the spike must be under-sampled at step 2 for this test to mean anything";
  EXPECT_LT(preintegrated, 0.1 * post) << "post " << post << ", pre-integrated " << preintegrated;
}

// The emission-absorption integral along a linear ramp through a piecewise-linear
// opacity, in closed form: with extinction s(w) = -ln(1 - a(w)) per voxel and a constant
// colour c, the ray's colour is c (1 - exp(-integral of s)), and on a piece where
// a = a0 + b w, the integral of -ln(1 - a0 - b w) dw is (u ln u - u) / b at u = 1 - a0 - b w.
double extinctionIntegral(double a0, double b, double w0, double w1) {
  auto primitive = [&](double w) {
    const double u = 1.0 - a0 - b * w;
    return std::abs(b) < 1e-15 ? -std::log(u) * w : (u * std::log(u) - u) / b;
  };
  return primitive(w1) - primitive(w0);
}

TEST_F(GpuTest, RampThroughPiecewiseLinearOpacityMatchesTheClosedForm) {
  // Ramp along x over 32 voxels: reconstructed w(x) = x / 32 on [0.5, 31.5], constant
  // w = 0.5/32 and 31.5/32 in the outer half voxels. Opacity: 0 up to w = 0.25, then
  // linear to 0.4 at w = 0.75, then linear to 0.1 at w = 1 (breakpoints on table entries).
  const int n = 32;
  struct Piece {
    double w0, w1, a0, b;
  };
  const Piece pieces[] = {{0.25, 0.75, -0.2, 0.8}, {0.75, 1.0, 1.3, -1.2}};
  auto integral = [&](double lo, double hi) {  // of s(w) dw over [lo, hi]
    double total = 0.0;
    for (const Piece& p : pieces) {
      const double a = std::max(lo, p.w0), b = std::min(hi, p.w1);
      if (b > a) total += extinctionIntegral(p.a0, p.b, a, b);
    }
    return total;
  };
  auto extinctionAt = [&](double w) {
    for (const Piece& p : pieces) {
      if (w >= p.w0 && w <= p.w1) return -std::log(1.0 - p.a0 - p.b * w);
    }
    return 0.0;
  };
  const double wLow = 0.5 / n, wHigh = (n - 0.5) / n;
  // dx = n dw on the linear part; half a voxel at each constant end.
  const double optical = n * integral(wLow, wHigh) + 0.5 * extinctionAt(wLow) + 0.5 * extinctionAt(wHigh);
  const double expected = 0.9 * -std::expm1(-optical);

  double previous = 1.0;
  for (double step : {2.0, 1.0, 0.5, 0.25, 1.0 / 16}) {
    TestScene test = buildScene(
        {{"volume", {{"generate", "ramp"}, {"size", {n, 4, 4}}}},
         {"window", {0, 1}},
         {"step", step},
         {"early_termination", false},
         {"lut_size", 4097},  // entries at multiples of 1/4096: the breakpoints are nodes
         {"transfer_function",
          {{"points",
            {{0.0, 0.9, 0.9, 0.9, 0.0},
             {0.25, 0.9, 0.9, 0.9, 0.0},
             {0.75, 0.9, 0.9, 0.9, 0.4},
             {1.0, 0.9, 0.9, 0.9, 0.1}}}}},
         {"camera", {{"projection", "orthographic"}, {"eye", {100, 2, 2}}, {"target", {0, 2, 2}}, {"ortho_height", 4}}},
         {"image", {{"width", 4}, {"height", 4}}}});
    render::Renderer renderer(context(), test.scene, test.volume.volume);
    const double error = std::abs(renderer.render().rgba[0] - expected);
    std::printf("ramp through piecewise-linear opacity, step %g: error %.3g\n", step, error);
    // The midpoint rule converges with the step until float compositing's floor: N samples
    // accumulate at most N 2^-24 (4e-5 at step 1/16 over 32 voxels; measured ~5e-7).
    if (step >= 0.5) {
      EXPECT_LT(error, previous) << "step " << step;
    } else {
      EXPECT_LT(error, (n / step) * 0x1p-24) << "step " << step;
    }
    previous = error;
  }
}

TEST_F(GpuTest, OrthographicMipIsTheColumnMaximum) {
  for (const char* interpolation : {"nearest", "trilinear"}) {
    // Trilinear at step 1 samples exactly at voxel centres; nearest at step 0.5 visits every voxel.
    const double step = std::string(interpolation) == "nearest" ? 0.5 : 1.0;
    TestScene test = buildScene(
        {{"volume", {{"generate", "blobs"}, {"size", {16, 12, 20}}, {"type", "uint8"}}},
         {"mode", "mip"},
         {"window", {0, 255}},
         {"interpolation", interpolation},
         {"step", step},
         {"transfer_function", {{"points", {{0, 0, 0, 0, 1}, {1, 1, 1, 1, 1}}}}},
         {"camera",
          {{"projection", "orthographic"}, {"eye", {8, 6, 500}}, {"target", {8, 6, 0}}, {"ortho_height", 12}}},
         {"image", {{"width", 16}, {"height", 12}}}});
    const Volume& volume = test.volume.volume;
    render::Renderer renderer(context(), test.scene, volume);
    const render::Frame frame = renderer.render();
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 16; ++x) {
        int columnMax = 0;
        // Image row 0 is the top: world y = 11 - row.
        for (int z = 0; z < 20; ++z)
          columnMax = std::max(columnMax, int(volume.as<uint8_t>()[volume.index(x, 11 - y, z)]));
        ASSERT_NEAR(frame.rgba[4 * (y * 16 + x)], columnMax / 255.0, 1e-6)
            << interpolation << " pixel " << x << "," << y;
      }
    }
  }
}

// MIP (MinIP) rays skip bricks whose values cannot beat the extreme they have seen: a bright
// (dark) slab at the front leaves the bricks behind it unsampled, and the image, depths
// included, is still the column's extreme and where it first occurs.
TEST_F(GpuTest, ExtremeRaysSkipBricksThatCannotBeatThem) {
  for (const char* mode : {"mip", "minip"}) {
    const bool mip = std::string(mode) == "mip";
    auto scene = [&](bool skipping) {
      return buildScene(
          {{"volume", {{"generate", "constant"}, {"size", {16, 16, 32}}, {"type", "uint8"}}},
           {"mode", mode},
           {"window", {0, 255}},
           {"interpolation", "nearest"},
           {"step", 0.5},
           {"brick_size", 8},
           {"empty_space_skipping", skipping},
           {"transfer_function", {{"points", {{0, 0, 0, 0, 1}, {1, 1, 1, 1, 1}}}}},
           {"camera",
            {{"projection", "orthographic"}, {"eye", {8, 8, 500}}, {"target", {8, 8, 0}}, {"ortho_height", 16}}},
           {"image", {{"width", 16}, {"height", 16}}}});
    };
    // A slab of 200 (MinIP: 20) at the front of the left half (x < 8), z in [26, 30);
    // everywhere else values strictly inside (20, 200) that vary per voxel, so that the
    // right half's extremes lie in bricks further back.
    auto fill = [&](Volume& volume) {
      auto v = volume.as<uint8_t>();
      for (int z = 0; z < 32; ++z) {
        for (int y = 0; y < 16; ++y) {
          for (int x = 0; x < 16; ++x) {
            const bool slab = x < 8 && z >= 26 && z < 30;
            v[volume.index(x, y, z)] = uint8_t(slab ? (mip ? 200 : 20) : 40 + (x * 7 + y * 13 + z * 29) % 150);
          }
        }
      }
    };
    TestScene skipped = scene(true), full = scene(false);
    fill(skipped.volume.volume);
    fill(full.volume.volume);
    const Volume& volume = skipped.volume.volume;
    render::Renderer skipping(context(), skipped.scene, volume), plain(context(), full.scene, full.volume.volume);
    const render::Frame a = skipping.render(), b = plain.render();
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) {
        int extreme = mip ? 0 : 255, firstZ = -1;
        for (int z = 31; z >= 0; --z) {  // front to back: the eye is on +z
          const int value = volume.as<uint8_t>()[volume.index(x, 15 - y, z)];
          if (mip ? value > extreme : value < extreme) {
            extreme = value;
            firstZ = z;
          }
        }
        const std::size_t p = 4 * std::size_t(y * 16 + x);
        ASSERT_NEAR(a.rgba[p], extreme / 255.0, 1e-6) << mode << " pixel " << x << "," << y;
        // Depth from the eye at z = 500 to the first sample in that voxel (samples at
        // z = 32 - 0.25 - 0.5 k, two per voxel).
        EXPECT_NEAR(a.rayInfo[p], 500.0 - (firstZ + 0.75), 1e-3) << mode << " pixel " << x << "," << y;
        EXPECT_EQ(a.rayInfo[p], b.rayInfo[p]) << mode << " pixel " << x << "," << y;
        // Without skipping every ray takes all 64 samples. With it, a ray through the slab
        // takes the 16 of the front brick (z 24..31) and, of the bricks behind, only its
        // last sample (the shorter final segment is read outside the brick walk).
        EXPECT_EQ(b.rayInfo[p + 1], 64.0f) << mode << " pixel " << x << "," << y;
        if (x < 8) {
          EXPECT_EQ(a.rayInfo[p + 1], 17.0f) << mode << " pixel " << x << "," << y;
        }
      }
    }
  }
}

// Composite rays sample a resident brick only from their first entry into either of its
// two occupancy parts to their last exit. One 32^3 brick holds two small cubes at opposite
// corners: the parts are the dual cells around each, [1.5, 6.5] and [25.5, 30.5] voxels
// per axis. A ray down -z through a cube takes the 10 samples of step 0.5 in its part;
// every ray also takes its last sample, read outside the brick walk. A 128^3 brick (more
// than 64 voxels: one box in the page table) holds the box around both, [1.5, 30.5], whose
// rays take 58 samples. The images are the one rendered without skipping.
TEST_F(GpuTest, CompositeRaysSampleOnlyTheOccupancyParts) {
  auto scene = [&](bool skipping, int brickSize) {
    TestScene test = buildScene(
        {{"volume", {{"generate", "constant"}, {"size", {32, 32, 32}}, {"type", "uint8"}}},
         {"window", {0, 255}},
         {"step", 0.5},
         {"brick_size", brickSize},
         {"early_termination", false},
         {"empty_space_skipping", skipping},
         {"transfer_function", {{"points", {{0, 1, 0.5, 0.2, 0}, {1, 1, 0.5, 0.2, 0.5}}}}},
         {"camera",
          {{"projection", "orthographic"}, {"eye", {16, 16, 500}}, {"target", {16, 16, 0}}, {"ortho_height", 32}}},
         {"image", {{"width", 32}, {"height", 32}}}});
    Volume& volume = test.volume.volume;
    auto v = volume.as<uint8_t>();
    for (int z = 0; z < 32; ++z)
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          const bool low = x >= 2 && x < 6 && y >= 2 && y < 6 && z >= 2 && z < 6;
          const bool high = x >= 26 && x < 30 && y >= 26 && y < 30 && z >= 26 && z < 30;
          v[volume.index(x, y, z)] = uint8_t(low || high ? 255 : 0);
        }
    return test;
  };
  TestScene full = scene(false, 32);
  render::Renderer plain(context(), full.scene, full.volume.volume);
  const render::Frame b = plain.render();
  auto inPart = [](int column, double lo, double hi) { return column + 0.5 >= lo && column + 0.5 <= hi; };
  for (const int brickSize : {32, 128}) {
    TestScene skipped = scene(true, brickSize);
    render::Renderer skipping(context(), skipped.scene, skipped.volume.volume);
    EXPECT_EQ(skipping.variant().occupancyParts, brickSize == 32);
    const render::Frame a = skipping.render();
    int sampled = 0;
    for (int row = 0; row < 32; ++row) {
      for (int x = 0; x < 32; ++x) {
        const int y = 31 - row;  // image row 0 is the top of the view
        const bool low = inPart(x, 1.5, 6.5) && inPart(y, 1.5, 6.5),
                   high = inPart(x, 25.5, 30.5) && inPart(y, 25.5, 30.5);
        const bool hull = inPart(x, 1.5, 30.5) && inPart(y, 1.5, 30.5);
        const float expected = brickSize == 32 ? (low || high ? 11.0f : 1.0f) : (hull ? 59.0f : 1.0f);
        const std::size_t p = 4 * std::size_t(row * 32 + x);
        sampled += a.rayInfo[p + 1] > 1.0f;
        EXPECT_EQ(a.rayInfo[p + 1], expected) << "bricks of " << brickSize << ", pixel " << x << "," << row;
        EXPECT_EQ(b.rayInfo[p + 1], 64.0f) << "pixel " << x << "," << row;
        for (int c = 0; c < 4; ++c) ASSERT_NEAR(a.rgba[p + c], b.rgba[p + c], 1e-6) << "pixel " << x << "," << row;
      }
    }
    EXPECT_EQ(sampled, brickSize == 32 ? 2 * 36 : 30 * 30);
  }
  EXPECT_GT(b.rgba[4 * std::size_t(28 * 32 + 3)], 0.5);  // the near cube is visible
}

TEST_F(GpuTest, AdditiveIntegratesPerVoxelLength) {
  json document = constantMedium(12, 1.0, 0.5);
  document["mode"] = "additive";
  document["volume"]["value"] = 0.05;  // windowed 0.05 over 12 voxels: 0.6
  document["transfer_function"] = {{"points", {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}}};
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  EXPECT_NEAR(frame.rgba[0], 0.6 * 0.6, 1e-5);  // colour 0.6 times opacity 0.6
}

TEST_F(GpuTest, AverageOfARampIsItsMean) {
  // The reconstructed ramp is linear inside and constant in the outer half voxels; the
  // midpoint rule at step 0.5 from the box face is exact for it, and the mean is 1/2.
  TestScene test = buildScene(
      {{"volume", {{"generate", "ramp"}, {"size", {16, 4, 4}}}},
       {"mode", "average"},
       {"window", {0, 1}},
       {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}}}},
       {"camera", {{"projection", "orthographic"}, {"eye", {100, 2, 2}}, {"target", {0, 2, 2}}, {"ortho_height", 4}}},
       {"image", {{"width", 4}, {"height", 4}}}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(frame.rgba[4 * i], 0.25, 1e-6) << "pixel " << i;
}

TEST_F(GpuTest, EarlyTerminationStopsWhereTheClosedFormSays) {
  json document = constantMedium(40, 1.0, 1.0);
  document["early_termination"] = 0.5;  // 1 - 0.7^2 = 0.51: the second sample terminates
  TestScene test = buildScene(document);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  EXPECT_NEAR(frame.rgba[0], 0.8 * 0.51, 1e-6);
  // Termination depth: entry at z = 40 (eye at z = 1000), second sample at 1.5 voxels in.
  EXPECT_NEAR(frame.rayInfo[0], 1000.0 - 40.0 + 1.5, 1e-3);
  EXPECT_EQ(frame.rayInfo[1], 2.0f);  // samples taken

  document["early_termination"] = 1.0;  // never reached with alpha < 1: the full integral
  TestScene full = buildScene(document);
  render::Renderer fullRenderer(context(), full.scene, full.volume.volume);
  EXPECT_NEAR(fullRenderer.render().rgba[0], 0.8 * (1.0 - std::pow(0.7, 40)), 1e-6);
}

TEST_F(GpuTest, IsosurfaceHitsWhereTheRampCrosses) {
  TestScene test = buildScene(
      {{"volume", {{"generate", "ramp"}, {"size", {32, 4, 4}}}},
       {"mode", "isosurface"},
       {"iso", 0.3},
       {"window", {0, 1}},
       {"camera", {{"projection", "orthographic"}, {"eye", {100, 2, 2}}, {"target", {0, 2, 2}}, {"ortho_height", 4}}},
       {"image", {{"width", 4}, {"height", 4}}}});
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  const render::Frame frame = renderer.render();
  // f(x) = x / 32 inside the ramp: the surface is at x = 9.6, 90.4 from the eye.
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(frame.rayInfo[4 * i], 100.0 - 0.3 * 32, 1e-3) << "pixel " << i;
    EXPECT_EQ(frame.rgba[4 * i + 3], 1.0f);
  }
}

}  // namespace
}  // namespace voltra::test
