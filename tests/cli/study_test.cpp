// `voltra study` as users meet it: a tiny study writes its three outputs with the right
// columns and rows, errors fall as the step shrinks, references are cached, peers are
// measured; bad sweeps and output folders are refused with exit 1 and nothing written.
// Every run has --validation.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_voltra.hpp"
#include "support/gpu_fixture.hpp"

namespace voltra::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

class StudyCommand : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    directory_ = makeTestDirectory("voltra-study-");
  }
  void TearDown() override {
    if (!directory_.empty()) fs::remove_all(directory_);
    GpuTest::TearDown();
  }

  CommandResult voltra(const std::string& arguments) { return runVoltra(arguments); }

  // A smooth 16^3 scene on a 16^2 image, without early termination so that nothing but
  // the step separates an image from the reference.
  fs::path tinyScene() {
    const nlohmann::json scene = {{"volume", {{"generate", "sphere"}, {"size", {16, 16, 16}}}},
                                  {"image", {{"width", 16}, {"height", 16}}},
                                  {"early_termination", false},
                                  {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 1, 0.8, 0.6, 0.3}}}}}};
    const fs::path path = directory_ / "tiny.json";
    std::ofstream(path) << scene.dump();
    return path;
  }

  fs::path out() const { return directory_ / "out"; }

  void expectRefused(const std::string& arguments, const std::string& needle) {
    const CommandResult run = voltra("study " + tinyScene().string() + " " + arguments + " --validation");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("voltra: error: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << run.output;
    for (const char* name : {"study.csv", "study.json", "error_vs_time.png"})
      EXPECT_FALSE(fs::exists(out() / name)) << name;
    for (const auto& entry : fs::recursive_directory_iterator(directory_)) {
      EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << "left " << entry.path();
    }
  }

  fs::path directory_;
};

TEST_F(StudyCommand, WritesTablesAndPlotWithErrorsFallingWithTheStep) {
  const CommandResult run = voltra("study " + tinyScene().string() + " --sweep step=1,0.5,0.25,0.125 --frames 2 -o " +
                                   out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;

  const auto csv = readCsv(out() / "study.csv");
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0], (std::vector<std::string>{"step", "method", "gpu_ms", "rmse", "rmse_rgb", "max_abs", "psnr",
                                              "samples", "pareto"}));
  EXPECT_EQ(csv[1][0], "1");
  EXPECT_EQ(csv[4][0], "0.125");

  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  const auto& rows = study["rows"];
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double rmse = rows[i]["rmse"];
    EXPECT_GT(rows[i]["gpu_ms"].get<double>(), 0.0);
    EXPECT_EQ(rows[i]["frames_gpu_ms"].size(), 2u);
    EXPECT_GT(rows[i]["samples"].get<double>(), 0.0);
    EXPECT_NEAR(rows[i]["psnr"].get<double>(), 20.0 * std::log10(1.0 / rmse), 1e-9);
    EXPECT_GE(rows[i]["max_abs"].get<double>(), rmse);
    EXPECT_NEAR(std::stod(csv[i + 1][3]), rmse, 1e-6 * rmse);
    if (i > 0) {
      EXPECT_LT(rmse, rows[i - 1]["rmse"].get<double>()) << "step " << rows[i]["step"];
    }
  }
  EXPECT_LT(rows[3]["rmse"].get<double>(), 0.25 * rows[0]["rmse"].get<double>());
  EXPECT_EQ(study["design"], "cartesian");
  EXPECT_EQ(study["reference_options"]["kind"], "cpu");
  ASSERT_EQ(study["references"].size(), 1u);
  EXPECT_TRUE(study["references"][0].contains("convergence_check"));
  EXPECT_LT(study["references"][0]["convergence_check"]["rmse"].get<double>(), 1e-4);
  EXPECT_TRUE(study["machine"].contains("cpu"));
  EXPECT_FALSE(study["device"].get<std::string>().empty());

  auto png = OIIO::ImageInput::open((out() / "error_vs_time.png").string());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->spec().width, 1280);
  EXPECT_EQ(png->spec().height, 800);

  // A rerun finds the reference in the folder.
  const std::string key = study["references"][0]["key"];
  EXPECT_TRUE(fs::exists(out() / ("reference-" + key + ".exr")));
  const CommandResult again =
      voltra("study " + tinyScene().string() + " --sweep step=1 --frames 1 -o " + out().string());
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("reused"), std::string::npos) << again.output;
}

// A volume file in place of a scene, as `voltra render` takes it: every configuration
// keeps what the base scene took from the header (ct-bone and its window for a CT in HU,
// the patient's front view).
TEST_F(StudyCommand, StudiesAVolumeFileWithItsHeaderDefaults) {
  const std::string ct = std::string(VOLTRA_SHARED_DATA_DIR) + "/shear.nii.gz";
  const CommandResult run =
      voltra("study " + ct + " --set image.width=16 --set image.height=16 --sweep step=2,1 --frames 2 -o " +
             out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  EXPECT_EQ(study["rows"].size(), 2u);
  const auto& settings = study["settings"];
  EXPECT_EQ(settings["window"], nlohmann::json::array({100.0, 1500.0}));
  EXPECT_EQ(settings["volume"]["patient_frame"], true);
  EXPECT_LT(settings["camera"]["eye"][1].get<double>(), settings["camera"]["target"][1].get<double>());  // anterior
  EXPECT_EQ(settings["camera"]["up"], nlohmann::json::array({0.0, 0.0, 1.0}));
}

TEST_F(StudyCommand, MethodsAreConfigurationsWithoutTheStep) {
  const CommandResult run =
      voltra("study " + tinyScene().string() + " --sweep interpolation=trilinear,nearest --sweep step=1,0.5 " +
             "--frames 1 --plot-metric rmse --target 1:1e-3 -o " + out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto csv = readCsv(out() / "study.csv");
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0][0], "interpolation");
  EXPECT_EQ(csv[0][1], "step");
  EXPECT_EQ(csv[1][2], "trilinear");
  EXPECT_EQ(csv[3][2], "nearest");
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  // Both methods share the trilinear post-classification reference.
  EXPECT_EQ(study["references"].size(), 1u);
  EXPECT_EQ(study["plot_metric"], "rmse");
  // Nearest is biased against the trilinear model: it stays further from the reference.
  EXPECT_GT(study["rows"][3]["rmse"].get<double>(), study["rows"][1]["rmse"].get<double>());
}

TEST_F(StudyCommand, DefaultDesignGivesEveryMethodACurve) {
  const CommandResult run =
      voltra("study " + tinyScene().string() + " --steps 1,0.5 --frames 1 -o " + out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  EXPECT_EQ(study["design"], "one-factor-at-a-time");
  // Baseline, jitter, nearest, pre-classification, pre-integration, skipping, and three early
  // terminations (0.95, 0.99, 0.999; the scene has it off), two steps each.
  EXPECT_EQ(study["rows"].size(), 18u);
  const auto csv = readCsv(out() / "study.csv");
  EXPECT_EQ(csv[0][0], "step");
  EXPECT_EQ(csv[0][5], "early_termination");
}

// The reference runs every ray to the end of the volume, so early termination shows as
// the error floor it is: with a reference that stopped at the same threshold the 0.99
// curve would fall as the step does.
TEST_F(StudyCommand, ReferenceDoesNotShareTheEarlyTermination) {
  const nlohmann::json scene = {{"volume", {{"generate", "sphere"}, {"size", {16, 16, 16}}}},
                                {"image", {{"width", 16}, {"height", 16}}},
                                {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {1, 1, 0.8, 0.6, 1.0}}}}}};
  const fs::path path = directory_ / "dense.json";
  std::ofstream(path) << scene.dump();
  const CommandResult run = voltra("study " + path.string() + " --sweep early_termination=0.99,false" +
                                   " --sweep step=0.5,0.125 --frames 1 -o " + out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  ASSERT_EQ(study["references"].size(), 1u);
  EXPECT_NE(study["references"][0]["description"].get<std::string>().find("no early termination"), std::string::npos);
  const auto& rows = study["rows"];  // 0.99 at 0.5, 0.125; off at 0.5, 0.125
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_GT(rows[1]["rmse_rgb"].get<double>(), 3.0 * rows[3]["rmse_rgb"].get<double>());
  EXPECT_GT(rows[1]["rmse_rgb"].get<double>(), 0.5 * rows[0]["rmse_rgb"].get<double>()) << "the floor";
}

// The estimate beside each row, and what --target-rmse picks, measured against the reference.
TEST_F(StudyCommand, RecordsEstimatesAndTargetPicks) {
  const CommandResult run = voltra("study " + tinyScene().string() +
                                   " --sweep step=1,0.5,0.25 --frames 2 --error-estimate --target-rmse 1e-2,3e-3 -o " +
                                   out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto csv = readCsv(out() / "study.csv");
  EXPECT_EQ(csv[0].back(), "estimate_rmse_rgb");
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  for (const auto& row : study["rows"]) {
    ASSERT_TRUE(row.contains("error_estimate")) << row.dump();
    const double ratio = row["error_estimate"]["rmse_rgb"].get<double>() / row["rmse_rgb"].get<double>();
    EXPECT_LT(ratio, 2.0) << row.dump();
    EXPECT_GT(ratio, 0.5) << row.dump();
    EXPECT_TRUE(row["error_estimate"]["by_source_rmse_rgb"].contains("step"));
  }
  const auto& picks = study["target_picks"];
  ASSERT_EQ(picks.size(), 2u);
  for (const auto& pick : picks) {
    const double target = pick["target_rmse"];
    EXPECT_TRUE(pick["met_by_estimate"].get<bool>());
    EXPECT_LE(pick["estimate_rmse_rgb"].get<double>(), target);
    EXPECT_LE(pick["rmse_rgb"].get<double>(), 1.25 * target) << pick.dump();
    EXPECT_GT(pick["gpu_ms"].get<double>(), 0.0);
    EXPECT_FALSE(pick["reference"].get<std::string>().empty());
  }
  EXPECT_TRUE(fs::exists(out() / "error_vs_time.png"));
}

TEST_F(StudyCommand, MeasuresPeersImagesAgainstTheReference) {
  // A flat grey 16 x 16 RGB image and a quoted point.
  const fs::path image = directory_ / "peer.png";
  std::vector<unsigned char> grey(16 * 16 * 3, 128);
  {
    auto output = OIIO::ImageOutput::create(image.string());
    ASSERT_TRUE(output);
    ASSERT_TRUE(output->open(image.string(), OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(output->write_image(OIIO::TypeDesc::UINT8, grey.data()));
    output->close();
  }
  const nlohmann::json peers = {
      {"points",
       {{{"renderer", "grey"}, {"setting", "flat"}, {"ms", 3.0}, {"image", "peer.png"}, {"frames_ms", {3.5, 3.0}}},
        {{"renderer", "quoted"}, {"ms", 7.7}, {"rmse_rgb", 1.5e-2}}}}};
  std::ofstream(directory_ / "peers.json") << peers.dump();
  // The scene after a --sweep: one value per --sweep, the scene stays the scene.
  const CommandResult run = voltra("study --sweep step=1 " + tinyScene().string() + " --frames 1 --peers " +
                                   (directory_ / "peers.json").string() + " -o " + out().string() + " --validation");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto study = nlohmann::json::parse(std::ifstream(out() / "study.json"));
  ASSERT_EQ(study["peers"].size(), 2u);
  EXPECT_TRUE(study["peers"][0]["measured"].get<bool>());
  EXPECT_GT(study["peers"][0]["rmse_rgb"].get<double>(), 0.05);  // a grey image is far from the sphere
  EXPECT_EQ(study["peers"][0]["frames_ms"].size(), 2u);          // other fields are carried through
  EXPECT_FALSE(study["peers"][1]["measured"].get<bool>());
  EXPECT_DOUBLE_EQ(study["peers"][1]["rmse_rgb"].get<double>(), 1.5e-2);
}

TEST_F(StudyCommand, RefusesBadSweepsAndOutputs) {
  const std::string o = " -o " + out().string();
  expectRefused("--sweep camera.fovv=1,2" + o, "camera.fovv: unknown key");
  expectRefused("--sweep step" + o, "expected KEY=V1,V2");
  expectRefused("--sweep step=" + o, "no values");
  expectRefused("--sweep step=1,,2" + o, "value 2 is empty");
  expectRefused("--sweep camera.eye=[0,0" + o, "missing ']'");
  expectRefused("--sweep step=0,1" + o, "step: must be > 0");
  expectRefused("--sweep step=1 --sweep step=2" + o, "given twice");
  expectRefused("--sweep volume.file=a.raw" + o, "one volume");
  expectRefused("--sweep animation.t=0.5" + o, "draws no transition");
  expectRefused("--steps 1 --sweep step=1" + o, "--steps");
  expectRefused("--target 50" + o, "--target");
  expectRefused("--sweep step=1 --target-rmse 1e-3,x" + o, "is not a number");
  expectRefused("--sweep step=1 --target-rmse 0" + o, "must be > 0");
  expectRefused("--peers " + (directory_ / "none.json").string() + o, "does not exist");
  std::ofstream(directory_ / "file") << "x";
  expectRefused("--sweep step=1 -o " + (directory_ / "file").string(), "is not a folder");
  expectRefused("--sweep step=1 -o " + (directory_ / "file" / "sub").string(), "cannot create the output folder");
}

}  // namespace
}  // namespace voltra::test
