// What a scene does not need is not built: the atlas encodings and specialization
// constants follow the scene (a MIP scene stores no gradients and runs no shading code).
#include <gtest/gtest.h>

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
      {R"({"shading": true, "classification": "pre"})", {AtlasEncoding::kClassified16, AtlasEncoding::kValueGradientFloat},
       shader::kGradientStored, true},
      {R"({"classification": "pre"})", {AtlasEncoding::kClassified16}, shader::kGradientNone, false},
      {R"({"mode": "isosurface", "shading": true, "volume": {"generate": "sphere", "size": [16, 16, 16], "type": "uint8"}})",
       {AtlasEncoding::kValueGradient16}, shader::kGradientStored, true},
  };
  for (const auto& expectation : expectations) {
    TestScene test = buildScene(nlohmann::json::parse(expectation.json));
    const render::Renderer renderer(context(), test.scene, test.volume.volume);
    EXPECT_EQ(renderer.stats().encodings, expectation.encodings) << expectation.json;
    EXPECT_EQ(renderer.variant().gradientSource, expectation.gradientSource) << expectation.json;
    EXPECT_EQ(renderer.variant().shading, expectation.shading) << expectation.json;
  }
}

}  // namespace
}  // namespace voltra::test
