// `voltra render --set render_mode=histogram2d` (and the 1D modes) through the binary: the
// chart written at the image's size with its report, the same bins as the CPU histogram of
// the same scene, and the refusals as one error line with no file left. No GPU is used.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "anim/histogram.hpp"
#include "anim/voxel_attributes.hpp"
#include "io/volume_source.hpp"
#include "run_voltra.hpp"
#include "scene/scene_json.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

class HistogramCli : public ::testing::Test {
 protected:
  void SetUp() override { directory_ = makeTestDirectory("voltra-histogram-"); }
  void TearDown() override { fs::remove_all(directory_); }
  fs::path file(const std::string& name) const { return directory_ / name; }
  fs::path writeScene(const nlohmann::json& scene, const std::string& name = "scene.json") {
    std::ofstream(file(name)) << scene.dump();
    return file(name);
  }
  std::vector<fs::path> files() const {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(directory_)) found.push_back(entry.path().filename());
    std::sort(found.begin(), found.end());
    return found;
  }
  fs::path directory_;
};

// The generated sphere, its edge hidden by the transfer function.
nlohmann::json sphereScene() {
  return nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [24, 24, 24]}, "window": [0, 1],
    "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.2, 0, 0, 0, 0], [0.21, 1, 0.5, 0, 0.4], [1, 1, 1, 1, 0.9]]},
    "animation": {"bins": {"intensity": 64, "gradient": 48}},
    "image": {"width": 240, "height": 248}})");
}

TEST_F(HistogramCli, TheChartsBinsAreTheCpuHistogramsNonEmptyBins) {
  const fs::path scene = writeScene(sphereScene());
  const CommandResult run = runVoltra("render " + scene.string() + " --set render_mode=histogram2d -o " +
                                      file("h.png").string() + " --report " + file("r.json").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  auto input = OIIO::ImageInput::open(file("h.png").string());
  ASSERT_TRUE(input);
  const int width = input->spec().width, height = input->spec().height, channels = input->spec().nchannels;
  ASSERT_EQ(width, 240);
  ASSERT_EQ(height, 248);
  std::vector<uint8_t> png(std::size_t(width) * height * channels);
  ASSERT_TRUE(input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, png.data()));
  const auto report = nlohmann::json::parse(std::ifstream(file("r.json")));
  const auto& plot = report["histogram"]["plot"];
  const int x0 = plot["x"], y0 = plot["y"];
  // 240 - 112 = 128 across for 64 bins, 248 - 104 = 144 up for 48 bins: 2 x 3 pixels each.
  ASSERT_EQ(plot["width"], 128);
  ASSERT_EQ(plot["height"], 144);
  const int cw = 2, ch = 3;

  // The CPU histogram of the same scene, prepared as the command prepares it.
  nlohmann::json document = sphereScene();
  Scene parsed = parseScene(document, ".");
  const io::LoadedVolume loaded = io::loadVolume(parsed.volume);
  resolveDefaults(parsed, loaded.volume);
  const anim::VoxelAttributes attributes = anim::computeVoxelAttributes(
      loaded.volume, makeWindowMap(loaded.volume, 0.0, 1.0), bakeTransferLut(parsed.transferFunction, 4096, 1.0), {});
  const anim::Histogram2d histogram = anim::histogram2d(attributes, 64, 48);
  EXPECT_EQ(report["histogram"]["voxels"], attributes.voxels.size());
  EXPECT_EQ(report["histogram"]["max_count"], histogram.maxCount);
  int nonEmpty = 0;
  for (int g = 0; g < 48; ++g) {
    for (int i = 0; i < 64; ++i) {
      const bool expected = histogram.counts[std::size_t(i + 64 * g)] > 0;
      nonEmpty += expected;
      for (int dy = 0; dy < ch; ++dy) {
        for (int dx = 0; dx < cw; ++dx) {
          const int x = x0 + i * cw + dx, y = y0 + (48 - 1 - g) * ch + dy;
          const uint8_t* p = &png[(std::size_t(y) * width + x) * channels];
          EXPECT_EQ(std::max({p[0], p[1], p[2]}) > 0, expected) << "bin " << i << ", " << g;
        }
      }
    }
  }
  EXPECT_GT(nonEmpty, 10);
}

TEST_F(HistogramCli, OneDimensionalModesWriteEveryFormat) {
  const fs::path scene = writeScene(sphereScene());
  for (const char* mode : {"histogram_intensity", "histogram_gradient"}) {
    for (const char* name : {"h.exr", "h.tiff"}) {
      const CommandResult run =
          runVoltra("render " + scene.string() + " --set render_mode=" + mode + " -o " + file(name).string());
      ASSERT_EQ(run.exitCode, 0) << mode << " " << name << ": " << run.output;
      auto input = OIIO::ImageInput::open(file(name).string());
      ASSERT_TRUE(input) << name;
      EXPECT_EQ(input->spec().width, 240);
      EXPECT_EQ(input->spec().height, 248);
      fs::remove(file(name));
    }
  }
}

TEST_F(HistogramCli, RefusalsAreOneLineAndLeaveNoFile) {
  nlohmann::json hidden = sphereScene();
  hidden["transfer_function"] = {{"points", {{0, 1, 1, 1, 0}, {1, 1, 1, 1, 0}}}};
  const fs::path invisible = writeScene(hidden, "hidden.json");
  const fs::path shown = writeScene(sphereScene());
  struct Case {
    std::string arguments, needle;
  };
  const Case cases[] = {
      {invisible.string() + " --set render_mode=histogram2d",
       "the histogram is empty: the transfer function shows no voxel"},
      {invisible.string() + " --set render_mode=histogram_intensity --frames 2",
       "--frames: render_mode \"histogram_intensity\""},
      {shown.string() + " --set render_mode=histogram2d --set image.width=150",
       "64 bins across (animation.bins.intensity) needs an image at least 176 pixels wide (image.width is 150)"},
      {shown.string() + " --set render_mode=histogram3d", "render_mode"},
      {shown.string() + " --set render_mode=histogram2d --error-estimate", "--error-estimate: render_mode"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const CommandResult run = runVoltra("render " + c.arguments + " -o " + file("h.png").string());
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output.rfind("voltra: error: ", 0), 0u) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_NE(run.output.find(c.needle), std::string::npos) << run.output;
    EXPECT_EQ(files(), (std::vector<fs::path>{"hidden.json", "scene.json"}));
  }
}

}  // namespace
}  // namespace voltra::test
