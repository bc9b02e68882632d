// The command line as users meet it: bad input gets one clear error naming the problem,
// a non-zero exit and no output file; good input writes the image and a report. Every
// run has --validation, so a validation message would fail it too.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "anim/voxel_attributes.hpp"
#include "io/volume_source.hpp"
#include "run_voltra.hpp"
#include "scene/scene_json.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

class Cli : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    directory_ = makeTestDirectory("voltra-cli-");
  }
  void TearDown() override {
    if (!directory_.empty()) fs::remove_all(directory_);
    GpuTest::TearDown();
  }

  CommandResult voltra(const std::string& arguments) { return runVoltra(arguments); }

  fs::path file(const std::string& name) const { return directory_ / name; }
  fs::path writeText(const std::string& name, const std::string& text) {
    std::ofstream(file(name)) << text;
    return file(name);
  }
  fs::path writeScene(const nlohmann::json& scene) { return writeText("scene.json", scene.dump()); }
  fs::path writeRaw(const std::string& name, std::size_t bytes, const void* data = nullptr) {
    std::ofstream out(file(name), std::ios::binary);
    std::vector<char> zeros(bytes, 0);
    out.write(data ? static_cast<const char*>(data) : zeros.data(), std::streamsize(bytes));
    return file(name);
  }
  // A failure: exit 1, one line naming `needle`, and no image left behind.
  void expectRefused(const std::string& arguments, const std::string& needle) {
    const CommandResult run = voltra(arguments + " -o " + file("out.png").string() + " --validation");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << run.output;
    EXPECT_NE(run.output.find("voltra: error: "), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(file("out.png")));
    for (const auto& entry : fs::directory_iterator(directory_)) {
      EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << "left " << entry.path();
    }
  }

  static nlohmann::json rawScene(const fs::path& raw, std::vector<int> dims, const std::string& type) {
    return {{"volume", {{"file", raw.string()}, {"dims", dims}, {"type", type}}},
            {"image", {{"width", 32}, {"height", 32}}}};
  }

  fs::path directory_;
};

TEST_F(Cli, RendersTheDemoWithAReport) {
  const CommandResult run =
      voltra("render -o " + file("demo.png").string() + " --report " + file("report.json").string() +
             " --set image.width=64 --set image.height=48 --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  auto input = OIIO::ImageInput::open(file("demo.png").string());
  ASSERT_TRUE(input);
  EXPECT_EQ(input->spec().width, 64);
  EXPECT_EQ(input->spec().height, 48);
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  for (const char* key : {"gpu_ms", "upload_ms", "total_ms", "samples", "bricks_total", "bricks_skipped", "settings"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_GT(report["gpu_ms"].get<double>(), 0.0);
  EXPECT_GT(report["samples"].get<double>(), 0.0);
  EXPECT_EQ(report["settings"]["image"]["width"], 64);
  EXPECT_EQ(report["transfer_function_read"], "exact") << "the demo's composite at step 0.5";
  // "auto" is reported as the size chosen, and the brick count follows it.
  ASSERT_TRUE(report["settings"]["brick_size"].is_number_integer()) << report["settings"]["brick_size"];
  const int bricks = report["settings"]["brick_size"].get<int>();
  const int dims = 128;  // the demo volume
  const int perAxis = (dims + bricks - 1) / bricks;
  EXPECT_EQ(report["bricks_total"].get<int>(), perAxis * perAxis * perAxis);
}

TEST_F(Cli, FramesReportPerFrameTimesAndTheirMedian) {
  const CommandResult run =
      voltra("render -o " + file("orbit.exr").string() + " --report " + file("report.json").string() +
             " --frames 3 --orbit-deg 10 --set image.width=32 --set image.height=32 --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  ASSERT_EQ(report["frames"].size(), 3u);
  const double a = report["frames"][1], b = report["frames"][2];
  EXPECT_DOUBLE_EQ(report["median_gpu_ms"].get<double>(), 0.5 * (a + b));
}

TEST_F(Cli, ErrorEstimateIsReportedBySource) {
  const CommandResult run = voltra("render -o " + file("e.exr").string() + " --report " + file("report.json").string() +
                                   " --error-estimate --set image.width=32 --set image.height=32 --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  ASSERT_TRUE(report.contains("error_estimate"));
  const auto& estimate = report["error_estimate"];
  EXPECT_GT(estimate["rmse"].get<double>(), 0.0);
  EXPECT_GE(estimate["max_abs"].get<double>(), estimate["rmse"].get<double>());
  EXPECT_GT(estimate["extra_ms"].get<double>(), 0.0);
  EXPECT_EQ(estimate["half_step"].get<double>(), 0.25);
  // The demo: composite at step 0.5 with the exact function, no jitter, a float image.
  const auto& sources = estimate["by_source"];
  EXPECT_EQ(sources.size(), 2u) << sources.dump();
  for (const char* name : {"step", "early_termination"}) {
    ASSERT_TRUE(sources.contains(name)) << name;
    EXPECT_GE(sources[name]["rmse"].get<double>(), 0.0);
    EXPECT_FALSE(sources[name]["how"].get<std::string>().empty());
  }
  EXPECT_GT(sources["step"]["rmse"].get<double>(), 0.0);
}

// An 8-bit PNG rounds what was rendered: the estimate counts it, exactly as written.
TEST_F(Cli, PngRoundingIsPartOfTheEstimate) {
  const std::string common =
      " --error-estimate --set image.width=32 --set image.height=32 --set early_termination=0.99"
      " --validation --report ";
  ASSERT_EQ(voltra("render -o " + file("e.exr").string() + common + file("exr.json").string()).exitCode, 0);
  ASSERT_EQ(voltra("render -o " + file("e.png").string() + common + file("png.json").string()).exitCode, 0);
  std::vector<float> exr(32 * 32 * 4), png(32 * 32 * 4);
  for (auto [path, pixels] : {std::pair{file("e.exr"), &exr}, std::pair{file("e.png"), &png}}) {
    auto input = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(input);
    ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels->data()));
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < exr.size(); i += 4) {
    for (int c = 0; c < 3; ++c) sum += std::pow(double(png[i + c]) - double(exr[i + c]), 2);
  }
  const double rounding = std::sqrt(sum / (32 * 32 * 3));
  const auto report = nlohmann::json::parse(std::ifstream(file("png.json")));
  const auto& sources = report["error_estimate"]["by_source"];
  ASSERT_TRUE(sources.contains("output_rounding")) << sources.dump();
  EXPECT_NEAR(sources["output_rounding"]["rmse"].get<double>(), rounding, 1e-3 * rounding);
  EXPECT_GT(rounding, 1e-4);
  const auto exrReport = nlohmann::json::parse(std::ifstream(file("exr.json")));
  EXPECT_FALSE(exrReport["error_estimate"]["by_source"].contains("output_rounding"));
}

// "auto" early termination follows the output: 0.999 for 8-bit PNG, 0.9999 for 16-bit TIFF
// and float EXR; a threshold the scene names wins.
TEST_F(Cli, AutoEarlyTerminationFollowsTheOutput) {
  const std::pair<std::string, nlohmann::json> expectations[] = {{"a.png", 0.999},
                                                                 {"a.tiff", 0.9999},
                                                                 {"a.exr", 0.9999},
                                                                 {"a.exr --set early_termination=0.95", 0.95},
                                                                 {"a.png --set early_termination=false", false}};
  for (const auto& [output, threshold] : expectations) {
    const CommandResult run =
        voltra("render -o " + file(output).string() + " --report " + file("report.json").string() +
               " --set image.width=16 --set image.height=16 --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
    EXPECT_EQ(report["settings"]["early_termination"], threshold) << output;
  }
}

TEST_F(Cli, TargetRmseRendersAtTheChosenSettings) {
  const CommandResult run = voltra("render -o " + file("t.exr").string() + " --report " + file("report.json").string() +
                                   " --target-rmse 2e-3 --set image.width=32 --set image.height=32 --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  ASSERT_TRUE(report.contains("target_rmse")) << report.dump();
  const auto& target = report["target_rmse"];
  EXPECT_TRUE(target["met"].get<bool>());
  EXPECT_LE(target["estimate_rmse"].get<double>(), 2e-3);
  EXPECT_EQ(target["estimate_rmse"], report["error_estimate"]["rmse"]);
  EXPECT_EQ(target["step"], report["settings"]["step"]);
  EXPECT_EQ(target["early_termination"], report["settings"]["early_termination"]);
  EXPECT_EQ(target["early_termination_from"], "the search");
  EXPECT_GE(target["trials"].size(), 2u);  // a step that met it, and the coarser one tried
  EXPECT_GT(target["search_ms"].get<double>(), 0.0);
  // A threshold the scene names stays.
  const CommandResult fixed = voltra(
      "render -o " + file("t.exr").string() + " --report " + file("report.json").string() +
      " --target-rmse 2e-3 --set early_termination=0.95 --set image.width=32 --set image.height=32 --validation");
  ASSERT_EQ(fixed.exitCode, 0) << fixed.output;
  const auto fixedReport = nlohmann::json::parse(std::ifstream(file("report.json")));
  EXPECT_EQ(fixedReport["target_rmse"]["early_termination"], 0.95);
  EXPECT_EQ(fixedReport["target_rmse"]["early_termination_from"], "the scene");
  expectRefused("render --target-rmse 0", "--target-rmse");
  // The sources are the raycaster's: a hybrid scene searches its raycast, splats alone have none.
  const CommandResult hybrid =
      voltra("render -o " + file("h.png").string() +
             " --target-rmse 1e-2 --set render_mode=hybrid --set hybrid.index=20 --set image.width=32"
             " --set image.height=32 --validation");
  EXPECT_EQ(hybrid.exitCode, 0) << hybrid.output;
  expectRefused("render --target-rmse 1e-2 --set render_mode=splats", "render_mode \"splats\" has no raycast");
  expectRefused("render --error-estimate --set render_mode=splats", "--error-estimate estimates the raycaster's");
}

// A one-frame render takes the voxel atlas where "auto" would take corners for a series
// (their upload costs more than one frame saves); asked for, corners are used anyway.
TEST_F(Cli, OneFrameRendersTakeTheVoxelAtlas) {
  const std::string nucleon = std::string(VOLTRA_SHARED_DATA_DIR) + "/nucleon/nucleon.nrrd";  // uint8
  const std::pair<std::string, std::string> expectations[] = {{"", "voxels"},
                                                              {" --frames 2", "corners"},
                                                              {" --error-estimate", "corners"},
                                                              {" --set value_atlas=corners", "corners"}};
  for (const auto& [arguments, atlas] : expectations) {
    const CommandResult run =
        voltra("render " + nucleon + " -o " + file("n.png").string() + " --report " + file("report.json").string() +
               " --set image.width=16 --set image.height=16" + arguments + " --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
    EXPECT_EQ(report["settings"]["value_atlas"], atlas) << arguments;
  }
}

TEST_F(Cli, RendersAVolumeFileGivenInsteadOfAScene) {
  const std::string nucleon = std::string(VOLTRA_SHARED_DATA_DIR) + "/nucleon/nucleon.nrrd";
  const CommandResult run =
      voltra("render " + nucleon + " -o " + file("nucleon.png").string() + " --report " + file("report.json").string() +
             " --set image.width=32 --set image.height=32 --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  EXPECT_EQ(report["settings"]["volume"]["file"], fs::absolute(nucleon).string());
  EXPECT_GT(report["samples"].get<double>(), 0.0);  // the default window and ramp show something
  EXPECT_TRUE(fs::exists(file("nucleon.png")));
}

// render takes the volume keys as info does: with "volume." and without.
TEST_F(Cli, RenderTakesVolumeKeysWithAndWithoutThePrefix) {
  std::vector<uint8_t> voxels;
  for (int i = 0; i < 8 * 8 * 8; ++i) voxels.insert(voxels.end(), {uint8_t(i % 7), uint8_t(i % 200)});
  const fs::path raw = writeRaw("two.raw", voxels.size(), voxels.data());
  writeText("two.raw.json", R"({"dims": [8, 8, 8], "type": "uint8", "components": 2})");
  for (const char* key : {"component=1", "volume.component=1"}) {
    const CommandResult run = voltra("render " + raw.string() + " --set " + key + " -o " + file("c.png").string() +
                                     " --set image.width=16 --set image.height=16 --validation");
    EXPECT_EQ(run.exitCode, 0) << key << ": " << run.output;
  }
}

TEST_F(Cli, RefusesMissingAndBrokenSceneFiles) {
  expectRefused("render " + file("nope.json").string(), "does not exist");
  expectRefused("render " + writeText("broken.json", "{\"volume\": ").string(), "not valid JSON");
  fs::create_directories(file("empty"));
  expectRefused("render " + file("empty").string(), "is empty");  // a folder is a volume (a DICOM series, say)
  expectRefused("render " + file("scan.nii.gz").string(), "does not exist");
  expectRefused("render --set camera.fovv=3", "camera.fovv: unknown key");
  expectRefused("render --set step=0", "step: must be > 0");
  expectRefused("render --set window=[2,2]", "zero width");
  expectRefused("render --set window=[200,100]", "lo must be below hi");
  expectRefused("render --set step=1e-9", "samples");
  expectRefused("render --set mode=xray", "mode");
  expectRefused("render --set transfer_evaluation=exact --set step=0.3", "not a power of two");
}

TEST_F(Cli, RefusesBadRawVolumes) {
  expectRefused("render " + writeScene(rawScene(file("missing.raw"), {8, 8, 8}, "uint8")).string(), "does not exist");
  const fs::path shortRaw = writeRaw("short.raw", 8 * 8 * 7);
  expectRefused("render " + writeScene(rawScene(shortRaw, {8, 8, 8}, "uint8")).string(), "needs 512");
  expectRefused("render " + writeScene(rawScene(shortRaw, {8, 0, 8}, "uint8")).string(), "volume.dims[1]");
  expectRefused("render " + writeScene(rawScene(shortRaw, {8, 8, 8}, "uint12")).string(), "volume.type");
  expectRefused("render " + writeScene(rawScene(directory_, {8, 8, 8}, "uint8")).string(), "is a directory");
}

TEST_F(Cli, RefusesBadOutputPaths) {
  const CommandResult unknown = voltra("render -o " + file("out.bmp").string());
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(unknown.output.find("unknown image type"), std::string::npos) << unknown.output;
  const CommandResult folder = voltra("render -o " + file("no/such/folder/out.png").string());
  EXPECT_EQ(folder.exitCode, 1);
  EXPECT_NE(folder.output.find("does not exist"), std::string::npos) << folder.output;
}

TEST_F(Cli, NanVoxelsAreReportedAndNeverReachTheImage) {
  std::vector<float> voxels(16 * 16 * 16);
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = float(i % 16) / 15.0f;
  voxels[100] = std::numeric_limits<float>::quiet_NaN();
  voxels[2000] = std::numeric_limits<float>::infinity();
  const fs::path raw = writeRaw("nan.raw", voxels.size() * 4, voxels.data());
  nlohmann::json scene = rawScene(raw, {16, 16, 16}, "float32");
  scene["shading"] = true;
  const CommandResult run = voltra("render " + writeScene(scene).string() + " -o " + file("nan.exr").string() +
                                   " --report " + file("report.json").string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("2 NaN or infinite voxels"), std::string::npos) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  EXPECT_EQ(report["non_finite_voxels"], 2);
  auto input = OIIO::ImageInput::open(file("nan.exr").string());
  ASSERT_TRUE(input);
  std::vector<float> pixels(32 * 32 * 4);
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
  for (float v : pixels) ASSERT_TRUE(std::isfinite(v));
}

// A file whose voxels all hold one value (an anonymised scan of zeros), or are all NaN,
// renders the background with a warning naming the value, not an opaque box.
TEST_F(Cli, ConstantVolumesRenderEmptyWithAWarning) {
  const std::vector<std::uint8_t> zeros(16 * 16 * 16, 0);
  const std::vector<float> nan(16 * 16 * 16, std::numeric_limits<float>::quiet_NaN());
  const std::pair<nlohmann::json, std::string> cases[] = {
      {rawScene(writeRaw("zeros.raw", zeros.size(), zeros.data()), {16, 16, 16}, "uint8"), "(0)"},
      {rawScene(writeRaw("nan.raw", nan.size() * 4, nan.data()), {16, 16, 16}, "float32"), "(NaN)"}};
  for (const auto& [scene, value] : cases) {
    const CommandResult run =
        voltra("render " + writeScene(scene).string() + " -o " + file("out.png").string() + " --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("volume is constant " + value + ": nothing to show"), std::string::npos) << run.output;
    auto input = OIIO::ImageInput::open(file("out.png").string());
    ASSERT_TRUE(input);
    std::vector<std::uint8_t> pixels(32 * 32 * 4);
    ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, pixels.data()));
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
      ASSERT_EQ(pixels[i] + pixels[i + 1] + pixels[i + 2], 0)
          << value << ": pixel " << i / 4 << " is not the background";
    }
  }
}

TEST_F(Cli, RendersATransitionFrameAtTheTGiven) {
  const nlohmann::json scene = {
      {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
      {"image", {{"width", 48}, {"height", 32}}},
      {"animation",
       {{"to", "histogram2d"}, {"degree", 2}, {"delay", {{"attribute", "intensity"}, {"value", "optimal"}}}}},
      {"trajectories", {{"select", {{"sphere", {{"centre", {8, 8, 8}}, {"diameter", 4}}}}}, {"max_lines", 3}}}};
  const fs::path path = writeScene(scene);
  std::size_t previous = 0;
  for (const char* t : {"0", "0.5", "1"}) {
    const CommandResult run =
        voltra("render " + path.string() + " --set animation.t=" + t + " -o " + file("frame.png").string() +
               " --report " + file("report.json").string() + " --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
    const std::size_t splats = report["splats_drawn"].get<std::size_t>();
    EXPECT_GE(splats, previous) << t;  // forward: the departed prefix only grows
    previous = splats;
    EXPECT_EQ(report["lines_drawn"].get<std::size_t>(), 3u * 32u) << t;
    EXPECT_DOUBLE_EQ(report["settings"]["animation"]["t"].get<double>(), std::stod(t));
  }
  EXPECT_GT(previous, 100u);
  expectRefused("render " + path.string() + " --set splats.blend=sorted", "splats.blend \"sorted\"");
  expectRefused("render " + path.string() + " --set animation.t=1.5", "animation.t");
}

TEST_F(Cli, RendersAWeightStateOfThreeEndpoints) {
  const nlohmann::json scene = {
      {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
      {"image", {{"width", 48}, {"height", 32}}},
      {"animation",
       {{"endpoints",
         {{"representations", {"volume", "histogram2d", "histogram_gradient"}}, {"from", "volume"}, {"to", {0, 0}}}},
        {"t", 0.5}}},
      {"trajectories", {{"select", {{"sphere", {{"centre", {8, 8, 8}}, {"diameter", 4}}}}}, {"max_lines", 3}}}};
  const fs::path path = writeScene(scene);
  const CommandResult run = voltra("render " + path.string() + " -o " + file("frame.png").string() + " --report " +
                                   file("report.json").string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
  EXPECT_GT(report["splats_drawn"].get<std::size_t>(), 100u);
  EXPECT_EQ(report["lines_drawn"].get<std::size_t>(), 3u * 32u);
  EXPECT_EQ(report["settings"]["animation"]["endpoints"]["representations"][2], "histogram_gradient");
  expectRefused("render " + path.string() + " --set animation.endpoints.polygon=[[0,0],[1,1],[2,2]]",
                "degenerate triangle");
  expectRefused("render " + path.string() + " --set animation.degree=3", "straight line");
  expectRefused("render " + path.string() + " --set animation.to=volume", "animation.from and .to do not apply");
}

// trajectories.select.histogram: the lines drawn are the animated voxels whose attributes
// lie in the region, counted here by brute force over the attributes (the scene as rendered).
TEST_F(Cli, AHistogramNeighbourhoodDrawsOneLinePerVoxelItHolds) {
  const nlohmann::json disc = {{"disc", {{"centre", {0.5, 0.3}}, {"radius", 0.25}}}};
  const nlohmann::json rectangle = {{"rectangle", {{"min", {0.2, 0.0}}, {"max", {0.6, 0.5}}}}};
  for (const nlohmann::json& region : {disc, rectangle}) {
    const nlohmann::json scene = {
        {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
        {"image", {{"width", 32}, {"height", 32}}},
        {"animation", {{"to", "histogram2d"}, {"delay", {{"attribute", "intensity"}}}, {"t", 0.5}}},
        {"trajectories", {{"select", {{"histogram", region}}}, {"max_lines", 65536}, {"segments", 3}}}};
    const CommandResult run = voltra("render " + writeScene(scene).string() + " -o " + file("frame.png").string() +
                                     " --report " + file("report.json").string() + " --validation");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto report = nlohmann::json::parse(std::ifstream(file("report.json")));
    Scene rendered = parseScene(report["settings"], ".");
    const io::LoadedVolume loaded = io::loadVolume(rendered.volume);
    resolveDefaults(rendered, loaded.volume);
    const anim::VoxelAttributes attributes = anim::computeVoxelAttributes(
        loaded.volume, makeWindowMap(loaded.volume, rendered.window->x, rendered.window->y),
        bakeTransferLut(rendered.transferFunction, rendered.lutSize, 1.0), {});
    std::size_t inside = 0;
    for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
      const double u = voxel.intensity, v = voxel.gradient / attributes.gradientMax;
      inside += region.contains("disc") ? (u - 0.5) * (u - 0.5) + (v - 0.3) * (v - 0.3) <= 0.25 * 0.25
                                        : u >= 0.2 && u <= 0.6 && v >= 0.0 && v <= 0.5;
    }
    EXPECT_GT(inside, 0u) << region;
    EXPECT_LT(inside, attributes.voxels.size()) << region;
    EXPECT_EQ(report["lines_drawn"].get<std::size_t>(), inside * 3) << region;
  }
}

}  // namespace
}  // namespace voltra::test
