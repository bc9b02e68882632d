// `voltra view` as a user's script drives it: under Xvfb (xvfb-run wraps the viewer alone),
// a scripted run on a small dataset orbits, edits the transfer function, takes a screenshot
// and saves the scene; `voltra render` of the saved scene must give the screenshot. Without
// a display the viewer is one error line. Every run has --validation.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "anim/voxel_attributes.hpp"
#include "io/volume_source.hpp"
#include "run_voltra.hpp"
#include "scene/scene_json.hpp"
#include "scene/view_frame.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

const std::string kNucleon = std::string(VOLTRA_SHARED_DATA_DIR) + "/nucleon/nucleon.nrrd";

std::vector<float> readRgba(const fs::path& path, int& width, int& height) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) return {};
  width = input->spec().width;
  height = input->spec().height;
  std::vector<float> pixels(std::size_t(width) * height * input->spec().nchannels);
  input->read_image(0, 0, 0, input->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  return pixels;
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

glm::dvec3 vec3(const nlohmann::json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

class View : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    directory_ = makeTestDirectory("voltra-view-");
  }
  void TearDown() override {
    if (!directory_.empty()) fs::remove_all(directory_);
    GpuTest::TearDown();
  }
  fs::path file(const std::string& name) const { return directory_ / name; }
  // The viewer on its own X server: the test suite needs xvfb-run (scripts/setup.sh installs it).
  CommandResult viewUnderXvfb(const std::string& arguments) {
    if (std::system("command -v xvfb-run > /dev/null") != 0) {
      ADD_FAILURE() << "xvfb-run is missing (Debian: apt-get install xvfb xauth)";
      return {};
    }
    // -noreset: an X server that resets when its last client leaves signals xvfb-run (SIGUSR1)
    // again, which can interrupt its clean-up and make it exit 5 (about one run in three where
    // the viewer exits at once with an error) and leave the server running.
    return runCommand("xvfb-run -a -s '-screen 0 320x240x24 -noreset' " + std::string(VOLTRA_BINARY) + " view " +
                      arguments);
  }
  // `script` played by the viewer on `source` (a scene or dataset, and options), with
  // validation on and the frames logged to frames.json.
  CommandResult viewScript(const std::string& source, const nlohmann::json& script) {
    std::ofstream(file("events.json")) << script.dump();
    return viewUnderXvfb(source + " --validation --script " + file("events.json").string() + " --frames-log " +
                         file("frames.json").string());
  }
  fs::path directory_;
};

TEST_F(View, ScriptedEditsAndScreenshotMatchRenderOfTheSavedScene) {
  // The default scene's camera, for the orbit's check.
  const CommandResult start = runVoltra("render " + kNucleon + " --set image.width=64 --set image.height=64 -o " +
                                        file("start.png").string() + " --report " + file("start.json").string());
  ASSERT_EQ(start.exitCode, 0) << start.output;
  const nlohmann::json startCamera = readJson(file("start.json"))["settings"]["camera"];

  // Six frames of 10 degrees of azimuth, then a red, more opaque point in the middle of the
  // transfer function, a narrower window and a finer step, then still, screenshot, save.
  const nlohmann::json script = {{"events",
                                  {{{"orbit", {10, 0}}, {"frames", 6}},
                                   {{"add_point", {0.5, 1.0, 0.1, 0.1, 0.8}}},
                                   {{"set", {{"window", {20, 200}}, {"step", 0.25}}}},
                                   {{"orbit", {0, 0}}, {"frames", 3}},
                                   {{"still", true}},
                                   {{"screenshot", file("view.png").string()}},
                                   {{"screenshot", file("view.exr").string()}},
                                   {{"save_scene", file("saved.json").string()}}}}};
  const CommandResult run =
      viewScript(kNucleon + " --set image.width=64 --set image.height=64 --budget-ms 0.01", script);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("frames "), std::string::npos) << run.output;

  // The orbit: 60 degrees about up through the target, at the same distance.
  const nlohmann::json saved = readJson(file("saved.json"));
  const glm::dvec3 target = vec3(startCamera["target"]);
  const glm::dvec3 before = vec3(startCamera["eye"]) - target, after = vec3(saved["camera"]["eye"]) - target;
  EXPECT_NEAR(glm::length(after), glm::length(before), 1e-9 * glm::length(before));
  EXPECT_NEAR(std::acos(glm::dot(before, after) / (glm::length(before) * glm::length(after))) * 180.0 / M_PI, 60.0,
              1e-6);
  // The edits, as the saved scene names them.
  EXPECT_EQ(saved["window"], nlohmann::json({20.0, 200.0}));
  EXPECT_EQ(saved["step"], 0.25);
  bool redPoint = false;
  for (const auto& point : saved["transfer_function"]["points"]) {
    redPoint |= point == nlohmann::json({0.5, 1.0, 0.1, 0.1, 0.8});
  }
  EXPECT_TRUE(redPoint) << saved["transfer_function"].dump();

  // The frames log: the orbit rendered at the coarsest level (a budget of 0.01 ms fits
  // nothing), the still frame at full size; the edits took change paths (no renderer built
  // again after the first of each level).
  const nlohmann::json log = readJson(file("frames.json"));
  int interactive = 0, full = 0;
  std::set<int> builtLevels;
  for (const auto& frame : log["frames"]) {
    if (frame.value("build_ms", 0.0) > 0.0) {
      EXPECT_TRUE(builtLevels.insert(frame["level"].get<int>()).second) << "level built twice: " << frame.dump();
    }
    if (frame["stage"] == "interactive") {
      ++interactive;
      EXPECT_EQ(frame["width"], 8) << frame.dump();  // 64 / 8
    }
    if (frame["stage"] == "full") {
      ++full;
      EXPECT_EQ(frame["width"], 64) << frame.dump();
    }
  }
  EXPECT_GE(interactive, 9);
  EXPECT_GE(full, 1);

  // The saved scene, rendered: the viewer's full-quality frame within the suite's tolerances.
  const CommandResult render =
      runVoltra("render " + file("saved.json").string() + " -o " + file("render.png").string() + " --validation");
  ASSERT_EQ(render.exitCode, 0) << render.output;
  int w = 0, h = 0, rw = 0, rh = 0;
  const std::vector<float> shot = readRgba(file("view.png"), w, h);
  const std::vector<float> rendered = readRgba(file("render.png"), rw, rh);
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 64);
  ASSERT_EQ(rw, w);
  ASSERT_EQ(rh, h);
  ASSERT_EQ(shot.size(), rendered.size());
  double maxAbs = 0.0, sumSquares = 0.0, redSum = 0.0, greenSum = 0.0;
  for (std::size_t i = 0; i < shot.size(); ++i) {
    const double d = std::abs(double(shot[i]) - rendered[i]);
    maxAbs = std::max(maxAbs, d);
    sumSquares += d * d;
    if (i % 4 == 0) redSum += shot[i];
    if (i % 4 == 1) greenSum += shot[i];
  }
  EXPECT_LE(maxAbs, 2.0 / 255.0);
  EXPECT_LE(std::sqrt(sumSquares / double(shot.size())), 0.5 / 255.0);
  // Not an empty frame, and the red point shows.
  EXPECT_GT(redSum, 0.05 * w * h);
  EXPECT_GT(redSum, 1.5 * greenSum);
  // And not the scene it started from: the orbit and the edits show.
  int sw = 0, sh = 0;
  const std::vector<float> before0 = readRgba(file("start.png"), sw, sh);
  ASSERT_EQ(before0.size(), shot.size());
  double startDifference = 0.0;
  for (std::size_t i = 0; i < shot.size(); ++i)
    startDifference = std::max(startDifference, double(std::abs(shot[i] - before0[i])));
  EXPECT_GT(startDifference, 0.2);
  // The EXR holds the same frame in float.
  int ew = 0, eh = 0;
  const std::vector<float> exr = readRgba(file("view.exr"), ew, eh);
  ASSERT_EQ(exr.size(), shot.size());
  for (std::size_t i = 0; i < exr.size(); ++i) {
    ASSERT_NEAR(std::round(std::clamp(exr[i], 0.0f, 1.0f) * 255.0f) / 255.0f, shot[i], 1e-6) << i;
  }
}

TEST_F(View, AResizedWindowRendersAtItsNewSize) {
  const nlohmann::json script = {{"events",
                                  {{{"resize", {72, 56}}},
                                   {{"still", true}},
                                   {{"screenshot", file("resized.png").string()}},
                                   {{"save_scene", file("resized.json").string()}}}}};
  std::ofstream(file("resize.json")) << script.dump();
  const CommandResult run = viewUnderXvfb(
      kNucleon + " --set image.width=64 --set image.height=64 --validation --script " + file("resize.json").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  int w = 0, h = 0;
  EXPECT_FALSE(readRgba(file("resized.png"), w, h).empty());
  EXPECT_EQ(w, 72);
  EXPECT_EQ(h, 56);
  const nlohmann::json saved = readJson(file("resized.json"));
  EXPECT_EQ(saved["image"]["width"], 72);
  EXPECT_EQ(saved["image"]["height"], 56);
}

TEST_F(View, WithoutADisplayIsOneErrorLine) {
  const CommandResult bare =
      runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(VOLTRA_BINARY) + " view " + kNucleon);
  EXPECT_EQ(bare.exitCode, 1) << bare.output;
  EXPECT_EQ(bare.output.rfind("voltra: error: no display", 0), 0u) << bare.output;
  EXPECT_EQ(std::count(bare.output.begin(), bare.output.end(), '\n'), 1) << bare.output;
}

TEST_F(View, ABadScriptIsOneErrorLineNamingTheEvent) {
  std::ofstream(file("bad.json")) << R"({"events": [{"orbit": [1, 0]}, {"zoom": -2}]})";
  const CommandResult run = viewUnderXvfb(kNucleon + " --script " + file("bad.json").string());
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("voltra: error: script '"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("event 1 (zoom): the factor must be positive"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  // An edit the renderer refuses, while the script runs: one line naming the event.
  const nlohmann::json refusedScript = {{"events",
                                         {{{"orbit", {1, 0}}},
                                          {{"set", {{"transfer_evaluation", "exact"}, {"step", 0.3}}}},
                                          {{"screenshot", file("never.png").string()}}}}};
  std::ofstream(file("refused.json")) << refusedScript.dump();
  const CommandResult refused =
      viewUnderXvfb(kNucleon + " --set image.width=32 --set image.height=32 --script " + file("refused.json").string());
  EXPECT_EQ(refused.exitCode, 1) << refused.output;
  EXPECT_EQ(
      refused.output.rfind("voltra: error: script event 1 (set): transfer_evaluation \"exact\" is not possible", 0), 0u)
      << refused.output;
  EXPECT_EQ(std::count(refused.output.begin(), refused.output.end(), '\n'), 1) << refused.output;
  EXPECT_FALSE(fs::exists(file("never.png")));
}

TEST_F(View, ATransitionStepTakesTheChangePathAndMatchesRender) {
  // A transition scene; the script moves t, which must reach the renderers through
  // setAnimationStep (no level built twice), and the saved scene renders the same frame.
  const nlohmann::json scene = {
      {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
      {"image", {{"width", 48}, {"height", 48}}},
      {"animation", {{"to", "histogram2d"}, {"degree", 2}, {"delay", {{"attribute", "z"}, {"value", "optimal"}}}}}};
  std::ofstream(file("scene.json")) << scene.dump();
  const nlohmann::json script = {{"events",
                                  {{{"orbit", {0, 0}}, {"frames", 2}},
                                   {{"set", {{"animation.t", 0.4}}}},
                                   {{"orbit", {0, 0}}, {"frames", 2}},
                                   {{"still", true}},
                                   {{"screenshot", file("view.png").string()}},
                                   {{"save_scene", file("saved.json").string()}}}}};
  const CommandResult run = viewScript(file("scene.json").string(), script);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const nlohmann::json saved = readJson(file("saved.json"));
  EXPECT_DOUBLE_EQ(saved["animation"]["t"].get<double>(), std::round(0.4 * 16777216.0) / 16777216.0);
  const nlohmann::json log = readJson(file("frames.json"));
  EXPECT_EQ(log["edits_rebuilt"], 0) << "the step of t rebuilt the renderers";
  std::set<int> builtLevels;
  for (const auto& frame : log["frames"]) {
    if (frame.value("build_ms", 0.0) > 0.0) {
      EXPECT_TRUE(builtLevels.insert(frame["level"].get<int>()).second) << "level built twice: " << frame.dump();
    }
  }
  const CommandResult render =
      runVoltra("render " + file("saved.json").string() + " -o " + file("render.png").string() + " --validation");
  ASSERT_EQ(render.exitCode, 0) << render.output;
  int w = 0, h = 0, rw = 0, rh = 0;
  const std::vector<float> shot = readRgba(file("view.png"), w, h);
  const std::vector<float> rendered = readRgba(file("render.png"), rw, rh);
  ASSERT_EQ(shot.size(), rendered.size());
  double maxAbs = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < shot.size(); ++i) {
    maxAbs = std::max(maxAbs, double(std::abs(shot[i] - rendered[i])));
    sum += shot[i];
  }
  EXPECT_LE(maxAbs, 2.0 / 255.0);
  EXPECT_GT(sum, 0.0);
}

// Border jumps ("border" events, the panel's buttons and [ ]) take the change path and land
// on the k where a level departs or arrives: with the identity PTF level 0 departs at the
// first step (t' > s_0 = 0) and, at the optimal delay d = Q - 1, arrives at e_0 = 1 / Q.
TEST_F(View, BorderJumpsLandOnLevelBordersThroughTheChangePath) {
  const nlohmann::json scene = {
      {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
      {"image", {{"width", 32}, {"height", 32}}},
      {"animation", {{"to", "histogram2d"}, {"delay", {{"attribute", "z"}, {"value", "optimal"}}}}}};
  std::ofstream(file("scene.json")) << scene.dump();
  const nlohmann::json script = {{"events",
                                  {{{"border", "next"}},
                                   {{"save_scene", file("first.json").string()}},
                                   {{"border", "next"}},
                                   {{"save_scene", file("second.json").string()}},
                                   {{"border", "previous"}},
                                   {{"save_scene", file("back.json").string()}}}}};
  const CommandResult run = viewScript(file("scene.json").string(), script);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto kOf = [&](const char* name) {
    return std::llround(readJson(file(name))["animation"]["t"].get<double>() * 16777216.0);
  };
  EXPECT_EQ(kOf("first.json"), 1);
  const long long second = kOf("second.json");
  bool arrivalOfLevelZero = false;  // ceil(2^24 / Q) for the scene's Q levels along z
  for (long long q = 2; q <= 16; ++q) arrivalOfLevelZero |= second == (16777216 + q - 1) / q;
  EXPECT_TRUE(arrivalOfLevelZero) << second;
  EXPECT_EQ(kOf("back.json"), 1);
  EXPECT_EQ(readJson(file("frames.json"))["edits_rebuilt"], 0);
}

// Patient views (LPS) move the camera to the named side, with superior up for the lateral
// view and anterior up for the one from the head; the error estimate on demand equals
// `voltra render --error-estimate` of the saved scene (the same renderer, settings and
// 8-bit output). Without a patient frame a patient view is refused naming the event.
TEST_F(View, PatientViewsAndTheErrorEstimateOfTheFullFrame) {
  const nlohmann::json script = {{"events",
                                  {{{"view", "left"}},
                                   {{"save_scene", file("left.json").string()}},
                                   {{"view", "superior"}},
                                   {{"still", true}},
                                   {{"error_estimate", true}},
                                   {{"save_scene", file("superior.json").string()}}}}};
  const CommandResult run =
      viewScript(kNucleon + " --set image.width=32 --set image.height=32 --set volume.patient_frame=true", script);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto sideOf = [](const nlohmann::json& camera) {
    return glm::normalize(vec3(camera["eye"]) - vec3(camera["target"]));
  };
  const nlohmann::json left = readJson(file("left.json"))["camera"];
  EXPECT_NEAR(glm::distance(sideOf(left), glm::dvec3(1, 0, 0)), 0.0, 1e-9) << left.dump();  // LPS: left is +x
  EXPECT_NEAR(glm::distance(vec3(left["up"]), glm::dvec3(0, 0, 1)), 0.0, 1e-9) << left.dump();
  const nlohmann::json superior = readJson(file("superior.json"))["camera"];
  EXPECT_NEAR(glm::distance(sideOf(superior), glm::dvec3(0, 0, 1)), 0.0, 1e-9) << superior.dump();
  EXPECT_NEAR(glm::distance(vec3(superior["up"]), glm::dvec3(0, -1, 0)), 0.0, 1e-9) << superior.dump();

  const nlohmann::json estimates = readJson(file("frames.json"))["error_estimates"];
  ASSERT_EQ(estimates.size(), 1u);
  const CommandResult render =
      runVoltra("render " + file("superior.json").string() + " -o " + file("render.png").string() +
                " --error-estimate --report " + file("report.json").string() + " --validation");
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const nlohmann::json reported = readJson(file("report.json"))["error_estimate"];
  const double viewed = estimates[0]["rmse"].get<double>(), rendered = reported["rmse"].get<double>();
  EXPECT_GT(rendered, 0.0);
  EXPECT_NEAR(viewed, rendered, 1e-3 * rendered) << estimates.dump() << "\n" << reported.dump();
  EXPECT_EQ(estimates[0]["rmse_by_source"].size(), reported["by_source"].size());

  std::ofstream(file("patient.json")) << R"({"events": [{"view": "anterior"}]})";
  const CommandResult refused = viewUnderXvfb(
      kNucleon + " --set image.width=32 --set image.height=32 --set volume.patient_frame=false --script " +
      file("patient.json").string());
  EXPECT_EQ(refused.exitCode, 1) << refused.output;
  EXPECT_EQ(refused.output.rfind("voltra: error: script event 0 (view): the volume has no patient frame", 0), 0u)
      << refused.output;
  EXPECT_EQ(std::count(refused.output.begin(), refused.output.end(), '\n'), 1) << refused.output;
}

// The neighbourhood of the trajectories dragged on the 2D histogram (a scripted rectangle,
// as the panel sets it) and then picked on the volume (a scripted ctrl-click): each saved
// scene holds its selection, and the frames drawn hold one line per voxel of it.
TEST_F(View, AHistogramRectangleAndAPickSelectTheTrajectoriesDrawn) {
  const nlohmann::json scene = {
      {"volume", {{"generate", "blobs"}, {"size", {16, 16, 16}}}},
      {"image", {{"width", 48}, {"height", 48}}},
      {"animation", {{"to", "histogram2d"}, {"delay", {{"attribute", "intensity"}}}, {"t", 0.5}}},
      {"trajectories",
       {{"select", {{"sphere", {{"centre", {8, 8, 8}}, {"diameter", 1}}}}}, {"max_lines", 4096}, {"segments", 4}}}};
  std::ofstream(file("scene.json")) << scene.dump();
  // The pixel the volume's centre projects to, with the camera the scene resolves to.
  const CommandResult start = runVoltra("render " + file("scene.json").string() + " -o " + file("start.png").string() +
                                        " --report " + file("start.json").string());
  ASSERT_EQ(start.exitCode, 0) << start.output;
  Scene resolved = parseScene(readJson(file("start.json"))["settings"], ".");
  const ViewFrame frame = makeViewFrame(resolved.camera, 48, 48);
  const glm::dvec3 towards = glm::dvec3(8.0) - frame.eye;
  const glm::dvec2 q = glm::dvec2(glm::dot(towards, frame.right), glm::dot(towards, frame.up)) /
                       (glm::dot(towards, frame.forward) * frame.halfExtent / 24.0);
  const nlohmann::json script = {{"events",
                                  {{{"histogram_rectangle", {0.3, 0.2, 0.9, 0.7}}},
                                   {{"still", true}},
                                   {{"save_scene", file("rectangle.json").string()}},
                                   {{"pick", {24.0 + q.x, 24.0 - q.y, 5}}},
                                   {{"still", true}},
                                   {{"save_scene", file("picked.json").string()}}}}};
  const CommandResult run = viewScript(file("scene.json").string(), script);
  ASSERT_EQ(run.exitCode, 0) << run.output;

  const nlohmann::json rectangle = readJson(file("rectangle.json"));
  const nlohmann::json& region = rectangle["trajectories"]["select"]["histogram"]["rectangle"];
  EXPECT_EQ(region["min"], nlohmann::json({0.3, 0.2}));
  EXPECT_EQ(region["max"], nlohmann::json({0.9, 0.7}));
  EXPECT_FALSE(rectangle["trajectories"]["select"].contains("sphere"));
  // The rectangle's voxels by brute force over the animated voxels' attributes.
  Scene parsed = parseScene(rectangle, ".");
  const io::LoadedVolume loaded = io::loadVolume(parsed.volume);
  resolveDefaults(parsed, loaded.volume);
  const anim::VoxelAttributes attributes =
      anim::computeVoxelAttributes(loaded.volume, makeWindowMap(loaded.volume, parsed.window->x, parsed.window->y),
                                   bakeTransferLut(parsed.transferFunction, parsed.lutSize, 1.0), {});
  std::size_t inside = 0;
  for (const anim::AnimatedVoxel& voxel : attributes.voxels) {
    const double u = voxel.intensity, v = voxel.gradient / attributes.gradientMax;
    inside += u >= 0.3 && u <= 0.9 && v >= 0.2 && v <= 0.7;
  }
  ASSERT_GT(inside, 0u);
  ASSERT_LT(inside, 4096u);

  const nlohmann::json picked = readJson(file("picked.json"));
  const nlohmann::json& sphere = picked["trajectories"]["select"]["sphere"];
  EXPECT_EQ(sphere["diameter"], 5.0);
  EXPECT_FALSE(picked["trajectories"]["select"].contains("histogram"));
  const CommandResult render = runVoltra("render " + file("picked.json").string() + " -o " +
                                         file("picked.png").string() + " --report " + file("report.json").string());
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const std::size_t pickedLines = readJson(file("report.json"))["lines_drawn"].get<std::size_t>();
  EXPECT_GT(pickedLines, 0u);

  // Full-quality frames: first the rectangle's lines, then the picked sphere's.
  std::vector<std::size_t> full;
  const nlohmann::json log = readJson(file("frames.json"));
  for (const auto& entry : log["frames"]) {
    if (entry["stage"] == "full") full.push_back(entry["lines_drawn"].get<std::size_t>());
  }
  ASSERT_GE(full.size(), 2u);
  EXPECT_NE(std::find(full.begin(), full.end(), inside * 4), full.end()) << nlohmann::json(full).dump();
  EXPECT_EQ(full.back(), pickedLines) << nlohmann::json(full).dump();
}

// A histogram render mode is a chart `voltra render` writes, not a rendering to show, at
// the start or set by a script.
TEST_F(View, AHistogramRenderModeIsOneErrorLine) {
  const CommandResult run = viewUnderXvfb(kNucleon + " --set render_mode=histogram2d");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_EQ(run.output.rfind("voltra: error: render_mode \"histogram2d\" is a chart of the histogram", 0), 0u)
      << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  std::ofstream(file("chart.json")) << R"({"events": [{"set": {"render_mode": "histogram_intensity"}}]})";
  const CommandResult scripted =
      viewUnderXvfb(kNucleon + " --set image.width=32 --set image.height=32 --script " + file("chart.json").string());
  EXPECT_EQ(scripted.exitCode, 1) << scripted.output;
  EXPECT_NE(scripted.output.find("set: render_mode \"histogram_intensity\" is a chart of the histogram"),
            std::string::npos)
      << scripted.output;
  EXPECT_EQ(std::count(scripted.output.begin(), scripted.output.end(), '\n'), 1) << scripted.output;
}

}  // namespace
}  // namespace voltra::test
