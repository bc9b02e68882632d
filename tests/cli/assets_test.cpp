// assets/ as users meet it: every example scene renders its dataset (found at test time, so
// a new scene is covered), presets work from the command line, `voltra presets` lists them.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_voltra.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = VOLTRA_ASSETS_DIR;

std::vector<fs::path> filesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The image's RGBA, linear float.
std::vector<float> readPixels(const fs::path& file) {
  auto input = OIIO::ImageInput::open(file.string());
  if (!input) return {};
  const OIIO::ImageSpec& spec = input->spec();
  std::vector<float> pixels(std::size_t(spec.width) * spec.height * 4);
  if (!input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data())) return {};
  return pixels;
}

// The volume shows: some pixel's colour differs clearly from the first pixel's (a corner,
// the background), and no pixel is NaN or infinite.
void expectAVolumeShows(const std::vector<float>& pixels) {
  ASSERT_FALSE(pixels.empty());
  double spread = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    ASSERT_TRUE(std::isfinite(pixels[i])) << "pixel value " << i;
    if (i % 4 != 3) spread = std::max(spread, std::abs(double(pixels[i]) - double(pixels[i % 4])));
  }
  EXPECT_GT(spread, 0.05) << "a uniform image: the volume does not show";
}

class Assets : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (IsSkipped()) return;
    directory_ = makeTestDirectory("voltra-assets-");
  }
  void TearDown() override {
    if (!directory_.empty()) fs::remove_all(directory_);
    GpuTest::TearDown();
  }
  fs::path directory_;
};

TEST_F(Assets, EveryExampleSceneRenders) {
  const std::vector<fs::path> scenes = filesIn(kAssets / "scenes");
  ASSERT_FALSE(scenes.empty());
  for (const fs::path& scene : scenes) {
    SCOPED_TRACE(scene.filename().string());
    const fs::path image = directory_ / (scene.stem().string() + ".exr");
    const CommandResult run = runVoltra("render " + scene.string() + " -o " + image.string() +
                                        " --set image.width=64 --set image.height=64 --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    expectAVolumeShows(readPixels(image));
  }
}

// A head CT whose NIfTI scaling gives Hounsfield units, with a CT preset from the command
// line: the preset's window applies (the data's default would be [-100, 1500]) and bone shows.
TEST_F(Assets, CtPresetRendersAHeadCt) {
  const std::string head = std::string(VOLTRA_SHARED_DATA_DIR) + "/shear.nii.gz";
  const fs::path image = directory_ / "bone.exr", report = directory_ / "report.json";
  const CommandResult run =
      runVoltra("render " + head + " --set transfer_function.preset=ct-bone -o " + image.string() + " --report " +
                report.string() + " --set image.width=48 --set image.height=48 --set shading=true --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectAVolumeShows(readPixels(image));
  const auto settings = nlohmann::json::parse(std::ifstream(report))["settings"];
  const auto presets = nlohmann::json::parse(runVoltra("presets --json").output);
  const auto bone = std::find_if(presets.begin(), presets.end(), [](const auto& p) { return p["name"] == "ct-bone"; });
  ASSERT_NE(bone, presets.end());
  EXPECT_EQ(settings["window"], (*bone)["window"]);
  EXPECT_EQ(settings["transfer_function"]["points"], (*bone)["points"]) << "settings hold the expanded points";
  // An explicit window wins over the preset's.
  const CommandResult windowed =
      runVoltra("render " + head + " --set transfer_function.preset=ct-bone --set window=[0,800] -o " + image.string() +
                " --report " + report.string() + " --set image.width=16 --set image.height=16 --validation");
  ASSERT_EQ(windowed.exitCode, 0) << windowed.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(report))["settings"]["window"], nlohmann::json({0.0, 800.0}));
}

TEST(PresetsCommand, ListsEveryPreset) {
  const std::vector<fs::path> files = filesIn(kAssets / "presets");
  ASSERT_FALSE(files.empty());
  const CommandResult text = runVoltra("presets");
  ASSERT_EQ(text.exitCode, 0) << text.output;
  for (const fs::path& file : files) {
    const auto preset = nlohmann::json::parse(std::ifstream(file));
    const std::string description = preset["description"];
    EXPECT_NE(text.output.find(file.stem().string() + " "), std::string::npos) << file << " in:\n" << text.output;
    EXPECT_NE(text.output.find(description), std::string::npos) << description << " in:\n" << text.output;
  }
  EXPECT_NE(text.output.find("[100, 1500]"), std::string::npos) << "ct-bone's window:\n" << text.output;
  const CommandResult json = runVoltra("presets --json");
  ASSERT_EQ(json.exitCode, 0) << json.output;
  const auto listed = nlohmann::json::parse(json.output);
  ASSERT_EQ(listed.size(), files.size());
  std::set<std::string> names;
  for (const auto& preset : listed) {
    names.insert(preset["name"].get<std::string>());
    EXPECT_TRUE(preset["description"].is_string());
    EXPECT_TRUE(preset["points"].is_array() && !preset["points"].empty());
    EXPECT_EQ(preset["window"].is_array(), preset["name"].get<std::string>().starts_with("ct-")) << preset["name"];
  }
  for (const fs::path& file : files) EXPECT_TRUE(names.count(file.stem().string())) << file;
}

// Mistakes are one line naming the problem, exit 1 (no GPU needed: the scene fails first).
TEST(PresetsCommand, BadPresetsAreRefused) {
  const std::string nucleon = std::string(VOLTRA_SHARED_DATA_DIR) + "/nucleon/nucleon.nrrd";
  const fs::path out = fs::temp_directory_path() / ("voltra-presets-" + std::to_string(::getpid()) + ".png");
  const CommandResult unknown =
      runVoltra("render " + nucleon + " --set transfer_function.preset=ct-bones -o " + out.string());
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(
      unknown.output.find("voltra: error: transfer_function.preset: \"ct-bones\" is not a preset; presets: ct-bone, "),
      std::string::npos)
      << unknown.output;
  // The demo scene has points: a preset beside them is an error; replacing the object is not.
  const CommandResult both = runVoltra("render --set transfer_function.preset=ct-bone -o " + out.string());
  EXPECT_EQ(both.exitCode, 1);
  EXPECT_NE(both.output.find("transfer_function.preset and transfer_function.points"), std::string::npos)
      << both.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace voltra::test
