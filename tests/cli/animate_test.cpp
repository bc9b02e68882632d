// `voltra animate` through the binary: N numbered images and an MP4 read back through
// libavformat (frame count, size, rate), the report's steps and counts, the progress lines;
// and its refusals, each one `voltra: error:` line with exit status 1 and no file left,
// before any frame renders. Every run that renders has --validation.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "anim/frame_steps.hpp"
#include "run_voltra.hpp"
#include "support/gpu_fixture.hpp"
#include "support/video_probe.hpp"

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
  scene["render_mode"] = "hybrid";
  scene["animation"] = {{"to", "histogram2d"}, {"delay", {{"attribute", "z"}, {"value", "optimal"}}}};
  return scene;
}

// The runs that render: a GPU test, skipped (or failed under VOLTRA_REQUIRE_GPU) without one.
class AnimateRenders : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    directory_ = makeTestDirectory("voltra-animate-");
    std::ofstream(directory_ / "scene.json") << transitionScene().dump();
  }
  void TearDown() override {
    if (!directory_.empty()) fs::remove_all(directory_);
    GpuTest::TearDown();
  }
  fs::path file(const std::string& name) const { return directory_ / name; }
  std::string scene() const { return (directory_ / "scene.json").string(); }
  fs::path directory_;
};

TEST_F(AnimateRenders, WritesNumberedImagesAtEvenlySpacedStepsWithAReport) {
  const CommandResult run = runVoltra("animate " + scene() + " --frames 4 -o " + file("f_%02d.png").string() +
                                      " --report " + file("r.json").string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (int i = 0; i < 4; ++i) {
    const fs::path frame = file("f_0" + std::to_string(i) + ".png");
    auto input = OIIO::ImageInput::open(frame.string());
    ASSERT_TRUE(input) << frame;
    EXPECT_EQ(input->spec().width, 32);
    EXPECT_EQ(input->spec().height, 32);
  }
  EXPECT_FALSE(fs::exists(file("f_04.png")));
  // stderr is no terminal here: a line at each tenth, which for 4 frames is every frame.
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 4) << run.output;
  EXPECT_NE(run.output.find("voltra animate: 4/4 frames, "), std::string::npos) << run.output;

  const auto report = nlohmann::json::parse(std::ifstream(file("r.json")));
  const std::vector<uint32_t> steps = anim::frameSteps(0, 1u << 24, 4);
  ASSERT_EQ(report["frames"].size(), 4u);
  EXPECT_EQ(report["frame_count"], 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& frame = report["frames"][i];
    EXPECT_EQ(frame["k"], steps[i]);
    EXPECT_EQ(frame["t"], double(steps[i]) / double(1u << 24));
    EXPECT_TRUE(frame["passes"].contains("raycast_ms")) << frame;
    EXPECT_TRUE(frame["passes"].contains("splats_ms")) << frame;
    EXPECT_GT(frame["gpu_ms"].get<double>(), 0.0);
  }
  // Nothing has left at t = 0; at t = 1 every animated voxel is a splat in the histogram.
  EXPECT_EQ(report["frames"][0]["splats_drawn"], 0);
  EXPECT_GT(report["frames"][3]["splats_drawn"].get<std::size_t>(), report["frames"][1]["splats_drawn"]);
  for (const auto& frame : report["frames"])
    EXPECT_LE(frame["splats_reused"].get<std::size_t>(), frame["splats_drawn"].get<std::size_t>()) << frame;
  EXPECT_GT(report["mean_gpu_ms"].get<double>(), 0.0);
}

TEST_F(AnimateRenders, WritesAnMp4WhoseFramesSizeAndRateReadBack) {
  const CommandResult run =
      runVoltra("animate " + scene() + " --frames 6 --fps 12 --from 0.25 --to 0.75 -o " + file("t.mp4").string() +
                " --report " + file("r.json").string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const VideoProbe video = probeVideo(file("t.mp4"));
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 32);
  EXPECT_EQ(video.height, 32);
  EXPECT_EQ(video.decodedFrames, 6);
  EXPECT_EQ(video.streamFrames, 6);
  EXPECT_DOUBLE_EQ(video.fps, 12.0);
  EXPECT_NEAR(video.durationSeconds, 0.5, 1e-9);
  const auto report = nlohmann::json::parse(std::ifstream(file("r.json")));
  EXPECT_EQ(report["encoder"], "libx264");
  EXPECT_EQ(report["frames"][0]["k"], 1u << 22);
  EXPECT_EQ(report["frames"][5]["k"], 3u << 22);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(directory_)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"r.json", "scene.json", "t.mp4"})) << "no temporary file stays";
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
