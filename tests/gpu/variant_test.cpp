// What a scene does not need is not built: the atlas encodings and specialization
// constants follow the scene (a MIP scene stores no gradients and runs no shading code).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

TEST_F(GpuTest, ScenesBuildOnlyWhatTheyUse) {
  struct Expectation {
    const char* json;
    std::vector<AtlasEncoding> encodings;
    int gradientSource;
    bool shading;
  };
  const Expectation expectations[] = {
      {R"({"mode": "mip", "shading": true})", {AtlasEncoding::kValueFloat}, shader::kGradientNone, false},
      {R"({"shading": false})", {AtlasEncoding::kValueFloat}, shader::kGradientNone, false},
      {R"({"shading": true})", {AtlasEncoding::kValueGradientFloat}, shader::kGradientStored, true},
      {R"({"shading": true, "gradient": "on_the_fly"})", {AtlasEncoding::kValueFloat}, shader::kGradientOnTheFly, true},
      {R"({"shading": true, "classification": "pre"})",
       {AtlasEncoding::kClassified16, AtlasEncoding::kValueGradientFloat},
       shader::kGradientStored,
       true},
      {R"({"classification": "pre"})", {AtlasEncoding::kClassified16}, shader::kGradientNone, false},
      {R"({"mode": "isosurface", "shading": true, "volume": {"generate": "sphere", "size": [16, 16, 16], "type": "uint8"}})",
       {AtlasEncoding::kValueGradient16},
       shader::kGradientStored,
       true},
  };
  for (const auto& expectation : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(expectation.json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    EXPECT_EQ(renderer.plan().encodings, expectation.encodings) << expectation.json;
    EXPECT_EQ(renderer.variant().gradientSource, expectation.gradientSource) << expectation.json;
    EXPECT_EQ(renderer.variant().shading, expectation.shading) << expectation.json;
  }
}

// A uint8, uint16 or int16 volume read by value at trilinear samples, with gradients on
// the fly or none, gets a corner atlas (kCorners8 or kCorners16: one load per sample);
// every other scene keeps one texel per voxel.
TEST_F(GpuTest, CornerAtlasWhereItServesTheScene) {
  const char* bytes = R"("volume": {"generate": "blobs", "size": [24, 24, 24], "type": "uint8"})";
  const std::pair<std::string, bool> expectations[] = {
      {"{" + std::string(bytes) + "}", true},
      {"{" + std::string(bytes) + R"(, "mode": "mip", "shading": true})", true},
      {"{" + std::string(bytes) + R"(, "mode": "isosurface", "shading": false})", true},
      {"{" + std::string(bytes) + R"(, "mode": "isosurface"})", false},  // shaded unless told otherwise
      {"{" + std::string(bytes) + R"(, "classification": "preintegrated"})", true},
      {"{" + std::string(bytes) + R"(, "shading": true})", false},
      {"{" + std::string(bytes) + R"(, "gradient_opacity": 2})", false},
      {"{" + std::string(bytes) + R"(, "mode": "isosurface", "shading": true, "gradient": "on_the_fly"})", true},
      {"{" + std::string(bytes) + R"(, "gradient_opacity": 2, "gradient": "on_the_fly"})", true},
      {"{" + std::string(bytes) + R"(, "interpolation": "nearest"})", false},
      {"{" + std::string(bytes) + R"(, "classification": "pre"})", false},
      {"{" + std::string(bytes) + R"(, "value_atlas": "voxels"})", false},
      {R"({"volume": {"generate": "blobs", "size": [24, 24, 24], "type": "uint16"}})", true},
      {R"({"volume": {"generate": "blobs", "size": [24, 24, 24], "type": "int16"}, "mode": "minip"})", true},
      {R"({"volume": {"generate": "blobs", "size": [24, 24, 24], "type": "uint16"}, "shading": true})", false},
      {R"({"volume": {"generate": "blobs", "size": [24, 24, 24]}, "value_atlas": "auto"})", false},
  };
  for (const auto& [json, corners] : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    const VoxelType type = test.volume.volume.type();
    const int bits = type == VoxelType::kUint8 ? 8 : 16;
    EXPECT_EQ(renderer.variant().cornerBits, corners ? bits : 0) << json;
    EXPECT_EQ(isCornerAtlas(renderer.plan().encodings.front()), corners) << json;
    if (corners) {
      EXPECT_EQ(renderer.plan().encodings, std::vector<AtlasEncoding>{*cornerEncoding(type)}) << json;
    }
    EXPECT_EQ(renderer.plan().valueAtlas, corners ? ValueAtlas::kCorners : ValueAtlas::kVoxels) << json;
  }
}

// "corners" asked for where they cannot serve is an error naming why; "auto" leaves them
// out where all bricks resident would take more than 1 GiB, and "corners" is refused past
// what the device allocates at once.
TEST_F(GpuTest, CornerAtlasRefusedWhereItCannotServe) {
  const std::pair<const char*, const char*> refusals[] = {
      {R"({"value_atlas": "corners"})", "uint8, uint16 and int16 volumes only"},
      {R"({"value_atlas": "corners", "volume": {"generate": "blobs", "size": [16, 16, 16], "type": "uint8"},
           "shading": true})",
       "stored gradients"},
      {R"({"value_atlas": "corners", "volume": {"generate": "blobs", "size": [16, 16, 16], "type": "uint8"},
           "interpolation": "nearest"})",
       "trilinear"},
      {R"({"value_atlas": "corners", "volume": {"generate": "blobs", "size": [16, 16, 16], "type": "uint8"},
           "classification": "pre"})",
       "pre-classification"},
  };
  for (const auto& [json, reason] : refusals) {
    TestScene test = buildScene(nlohmann::json::parse(json));
    try {
      const render::Renderer renderer(context(), test.scene, test.volume.volume);
      ADD_FAILURE() << "accepted: " << json;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("value_atlas"), std::string::npos) << error.what();
    }
  }
  // 512^3 voxels in 32^3 bricks: 4096 slots of 34^3 texels, 1.29 GB of corners. A
  // constant 0 is transparent, so nothing is resident whatever the atlas.
  const char* large = R"({"volume": {"generate": "constant", "value": 0, "size": [512, 512, 512], "type": "uint8"},
                          "brick_size": 32})";
  TestScene test = buildScene(nlohmann::json::parse(large));
  EXPECT_FALSE(render::Renderer(context(), test.scene, test.volume.volume).variant().cornerBits != 0);
  test.scene.valueAtlas = ValueAtlas::kCorners;
  const bool fitsOneAllocation = 4096.0 * 34 * 34 * 34 * 8 <= double(context().limits().maxMemoryAllocationSize);
  if (fitsOneAllocation) {
    EXPECT_TRUE(render::Renderer(context(), test.scene, test.volume.volume).variant().cornerBits != 0);
  } else {
    EXPECT_THROW(render::Renderer(context(), test.scene, test.volume.volume), Error);
  }
}

// One slot for the whole volume serves composite scenes that fit a 3D image and one
// allocation; forcing it elsewhere is an error that says why.
TEST_F(GpuTest, WholeVolumeSlotWhereItFitsAndErrorsElsewhere) {
  const std::string sphere =
      R"({"volume": {"generate": "sphere", "size": [24, 24, 24]}, "atlas_slots": "whole_volume")";
  TestScene composite = buildScene(nlohmann::json::parse(sphere + "}"));
  const render::Renderer renderer(context(), composite.scene, composite.volume.volume);
  EXPECT_TRUE(renderer.variant().wholeVolumeAtlas);
  EXPECT_EQ(renderer.settings().atlasSlots, AtlasSlots::kWholeVolume);
  const auto expectRefusal = [&](const std::string& json, const std::string& reason) {
    TestScene test = buildScene(nlohmann::json::parse(json));
    try {
      render::Renderer refused(context(), test.scene, test.volume.volume);
      ADD_FAILURE() << "accepted: " << json;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find("atlas_slots"), std::string::npos) << error.what();
    }
  };
  expectRefusal(sphere + R"(, "mode": "mip"})", "composite only");
  const int wide = int(context().limits().maxImageDimension3D) + 100;
  expectRefusal(R"({"volume": {"generate": "constant", "value": 0.5, "size": [)" + std::to_string(wide) +
                    R"(, 4, 4]}, "window": [0, 1], "atlas_slots": "whole_volume"})",
                "maxImageDimension3D");
  // "auto" keeps a slot per brick for modes other than composite.
  TestScene mip =
      buildScene(nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [24, 24, 24]}, "mode": "mip"})"));
  EXPECT_FALSE(render::Renderer(context(), mip.scene, mip.volume.volume).variant().wholeVolumeAtlas);
}

// Composite post-classified samples evaluate the transfer function exactly where they can:
// the unrolled ramp counts and the step's exponent are specialization constants.
TEST_F(GpuTest, ExactTransferVariantFollowsTheScene) {
  struct Expectation {
    const char* json;
    bool exact;
    int alphaRamps, colorRamps, stepExponent;
  };
  const Expectation expectations[] = {
      {R"({})", true, 1, 1, -1},  // the grey ramp: one ramp each
      {R"({"step": 4, "shading": true})", true, 1, 1, 2},
      {R"({"transfer_function": {"points": [[0, 0, 0, 0, 0], [0.2, 1, 0, 0, 0], [0.4, 1, 1, 0, 0.5], [0.6, 0, 1, 1, 0.5],
                                            [1, 1, 1, 1, 1]]}})",
       true, 2, 4, -1},
      {R"({"step": 0.3})", false, 0, 0, 0},
      {R"({"transfer_evaluation": "table"})", false, 0, 0, 0},
      {R"({"mode": "mip"})", false, 0, 0, 0},
      {R"({"classification": "pre"})", false, 0, 0, 0},
      {R"({"classification": "preintegrated"})", false, 0, 0, 0},
  };
  for (const auto& expectation : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(expectation.json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    EXPECT_EQ(renderer.variant().exactTransfer, expectation.exact) << expectation.json;
    EXPECT_EQ(renderer.variant().alphaRamps, expectation.alphaRamps) << expectation.json;
    EXPECT_EQ(renderer.variant().colorRamps, expectation.colorRamps) << expectation.json;
    EXPECT_EQ(renderer.variant().stepExponent, expectation.stepExponent) << expectation.json;
  }
}

// An integer shininess is a specialization constant (x^n by squaring), any other takes pow().
TEST_F(GpuTest, IntegerShininessIsASpecializationConstant) {
  const std::pair<const char*, int> expectations[] = {
      {R"({"shading": true})", 10},
      {R"({"shading": {"shininess": 255}})", 255},
      {R"({"shading": {"shininess": 12.5}})", 0},
      {R"({"shading": {"shininess": 300}})", 0},
      {R"({"shading": {"shininess": 0.5}})", 0},
      {R"({"shading": false})", 0},
  };
  for (const auto& [json, power] : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    EXPECT_EQ(renderer.variant().shininessPower, power) << json;
  }
}

// "brick_size": "auto" resolves when the renderer is built: composite scenes take the
// size the cost model of volume/brick_size.hpp picks, other modes 32^3, a given size stays;
// bricks up to 64 voxels read two occupancy parts, larger ones one box.
TEST_F(GpuTest, AutoBrickSizeResolvesPerScene) {
  struct Expectation {
    std::string json;
    int brickSize;
    std::size_t bricks;
    bool wholeVolume;
  };
  // A constant volume has nothing to skip, so with a slot per brick the fewest crossings
  // win: one 128^3 brick holds all 96^3 voxels. With a whole-volume slot rays cross no
  // brick in their march, and the smallest bricks give the tightest runs.
  const std::string constant =
      R"({"volume": {"generate": "constant", "size": [96, 96, 96], "value": 0.5}, "window": [0, 1])";
  const std::string perBrick = constant + R"(, "atlas_slots": "per_brick")";
  const Expectation expectations[] = {
      {perBrick + "}", 128, 1, false},
      {constant + "}", 32, 27, true},
      {constant + R"(, "mode": "mip"})", 32, 27, false},
      {constant + R"(, "brick_size": 16})", 16, 216, true},
      {perBrick + R"(, "brick_size": "auto", "shading": true, "step": 4})", 128, 1, false},
  };
  for (const auto& expectation : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(expectation.json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    ASSERT_TRUE(renderer.settings().brickSize.has_value()) << expectation.json;
    EXPECT_EQ(*renderer.settings().brickSize, expectation.brickSize) << expectation.json;
    EXPECT_EQ(renderer.stats().bricksTotal, expectation.bricks) << expectation.json;
    EXPECT_EQ(renderer.variant().wholeVolumeAtlas, expectation.wholeVolume) << expectation.json;
    EXPECT_EQ(renderer.settings().atlasSlots,
              expectation.wholeVolume ? AtlasSlots::kWholeVolume : AtlasSlots::kPerBrick)
        << expectation.json;
    // The page table's form of the occupancy follows the size chosen.
    EXPECT_EQ(renderer.variant().occupancyParts, expectation.brickSize <= 64) << expectation.json;
  }
}

}  // namespace
}  // namespace voltra::test
