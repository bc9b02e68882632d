// `voltra animate` through the binary: its refusals, each one `voltra: error:` line with exit
// status 1 and no file left, before any frame renders.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_voltra.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

class AnimateCli : public ::testing::Test {
 protected:
  void SetUp() override { directory_ = makeTestDirectory("voltra-animate-"); }
  void TearDown() override { fs::remove_all(directory_); }
  fs::path file(const std::string& name) const { return directory_ / name; }
  fs::path writeScene(const std::string& name, const nlohmann::json& scene) {
    std::ofstream(file(name)) << scene.dump();
    return file(name);
  }
  std::vector<std::string> files() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(directory_)) found.push_back(entry.path().filename().string());
    std::sort(found.begin(), found.end());
    return found;
  }
  void expectRefused(const std::string& arguments, const std::string& needle) {
    SCOPED_TRACE(arguments);
    const std::vector<std::string> before = files();
    const CommandResult run = runVoltra("animate " + arguments);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output.rfind("voltra: error: ", 0), 0u) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << run.output;
    EXPECT_EQ(files(), before) << "a refused run leaves nothing";
  }
  fs::path directory_;
};

nlohmann::json staticScene() {
  return nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [16, 16, 16]},
    "image": {"width": 32, "height": 32}})");
}

nlohmann::json transitionScene() {
  nlohmann::json scene = staticScene();
  scene["animation"] = {{"to", "histogram2d"}};
  return scene;
}

TEST_F(AnimateCli, ASceneWithoutAnimationIsRefused) {
  const fs::path scene = writeScene("static.json", staticScene());
  expectRefused(scene.string() + " --frames 3 -o " + file("out.mp4").string(),
                "scene '" + scene.string() + "' has no \"animation\" key: voltra animate renders a transition");
  expectRefused("--frames 3 -o " + file("frames_%02d.png").string(), "the built-in demo has no \"animation\" key");
}

TEST_F(AnimateCli, FrameCountsRatesAndParametersOutOfRangeAreRefused) {
  const fs::path scene = writeScene("scene.json", transitionScene());
  const std::string out = " -o " + file("out.mp4").string();
  expectRefused(scene.string() + " --frames 0" + out, "--frames 0: an animation has 1 to 2^24 + 1 frames");
  expectRefused(scene.string() + " --frames -2" + out, "--frames -2");
  expectRefused(scene.string() + " --frames 3 --fps 0" + out, "--fps 0: must be in (0, 1000]");
  expectRefused(scene.string() + " --frames 3 --from 1.5" + out,
                "--from 1.5: must be a transition parameter t in [0, 1]");
  expectRefused(scene.string() + " --frames 3 --to -0.25" + out, "--to -0.25");
  expectRefused(scene.string() + out, "--frames is required");
  expectRefused(scene.string() + " --frames 3", "--output is required");
}

TEST_F(AnimateCli, OutputsThatAreNeitherAVideoNorAPatternAreRefused) {
  const fs::path scene = writeScene("scene.json", transitionScene());
  const std::string run = scene.string() + " --frames 3 -o ";
  expectRefused(run + file("frames.png").string(), "no %d for the frame number");
  expectRefused(run + file("frames.mkv").string(), "a video ends in .mp4");
  expectRefused(run + file("frames_%s.png").string(), "'%s' is not %d, %4d or %04d");
  expectRefused(run + file("f%d_%d.png").string(), "more than one %");
  expectRefused(run + file("frames_%04d.jpg").string(), "unknown image type '.jpg'");
  expectRefused(run + file("missing/out.mp4").string(), "does not exist");
  expectRefused(run + file("missing/f_%03d.png").string(), "does not exist");
  expectRefused(run + file("out.mp4").string() + " --report " + file("missing/r.json").string(), "report '");
}

TEST_F(AnimateCli, AHistogramRenderModeIsRefused) {
  nlohmann::json chart = transitionScene();
  chart["render_mode"] = "histogram2d";
  const fs::path scene = writeScene("chart.json", chart);
  expectRefused(scene.string() + " --frames 2 -o " + file("out.mp4").string(),
                "render_mode \"histogram2d\" draws a chart of the histogram");
}

}  // namespace
}  // namespace voltra::test
