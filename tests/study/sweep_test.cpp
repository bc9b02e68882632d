// --sweep parsing, the designs a study runs, and how methods are named.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "study/sweep.hpp"

namespace voltra::app {
namespace {

void expectError(const std::string& sweep, const std::string& needle) {
  try {
    parseSweep(sweep);
    ADD_FAILURE() << "accepted " << sweep;
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

TEST(Sweep, ParsesKeysAndValues) {
  const Sweep step = parseSweep("step=4,2, 1,0.5");
  EXPECT_EQ(step.key, "step");
  EXPECT_EQ(step.values, (std::vector<std::string>{"4", "2", "1", "0.5"}));
  const Sweep eye = parseSweep("camera.eye=[0,0,300],[0, 0, 400]");
  EXPECT_EQ(eye.values, (std::vector<std::string>{"[0,0,300]", "[0, 0, 400]"}));
  const Sweep quoted = parseSweep(R"(mode="a,b",mip)");
  EXPECT_EQ(quoted.values, (std::vector<std::string>{R"("a,b")", "mip"}));
  const Sweep tf = parseSweep(R"(transfer_function={"points":[[0,0,0,0,0],[1,1,1,1,1]]})");
  EXPECT_EQ(tf.values.size(), 1u);
}

TEST(Sweep, RefusesMalformedInput) {
  expectError("step", "expected KEY=V1,V2");
  expectError("=1,2", "expected KEY=V1,V2");
  expectError("step=", "no values");
  expectError("step=1,,2", "value 2 is empty");
  expectError("step=1,2,", "value 3 is empty");
  expectError("camera.eye=[0,0", "missing ']'");
  expectError("camera.eye=0,0]", "unbalanced");
  expectError("mode=\"mip", "unterminated");
  expectError("step=1,1", "listed twice");
  expectError("camera..eye=1", "empty key component");
  expectError("volume.file=a.raw,b.raw", "one volume");
}

TEST(Design, CartesianProductVariesTheLastSweepFastest) {
  const Design design = cartesianDesign({parseSweep("jitter=false,true"), parseSweep("step=1,0.5,0.25")});
  EXPECT_EQ(design.name, "cartesian");
  EXPECT_EQ(design.keys, (std::vector<std::string>{"jitter", "step"}));
  ASSERT_EQ(design.configurations.size(), 6u);
  EXPECT_EQ(*design.configurations[0].find("jitter"), "false");
  EXPECT_EQ(*design.configurations[0].find("step"), "1");
  EXPECT_EQ(*design.configurations[2].find("step"), "0.25");
  EXPECT_EQ(*design.configurations[3].find("jitter"), "true");
  EXPECT_EQ(*design.configurations[3].find("step"), "1");
  EXPECT_EQ(methodLabel(design.configurations[0]), "jitter off");
  EXPECT_EQ(methodLabel(design.configurations[4]), "jitter on");
}

TEST(Design, RefusesRepeatedKeysAndHugeProducts) {
  EXPECT_THROW(cartesianDesign({parseSweep("step=1,2"), parseSweep("step=3")}), Error);
  std::vector<Sweep> sweeps;
  for (const char* key : {"step", "iso", "lut_size", "jitter_seed", "gradient_opacity"}) {
    Sweep sweep{key, {}};
    for (int i = 0; i < 10; ++i) sweep.values.push_back(std::to_string(i + 1));
    sweeps.push_back(sweep);
  }
  EXPECT_THROW(cartesianDesign(sweeps), Error);  // 10^5 configurations
}

TEST(Design, DefaultVariesOneFactorAtATimeAroundTheScene) {
  Scene scene;  // composite, trilinear, post, no jitter, skipping, early termination 0.99
  const Design design = defaultDesign(scene, {"1", "0.5"});
  EXPECT_EQ(design.name, "one-factor-at-a-time");
  EXPECT_EQ(design.keys, (std::vector<std::string>{"step", "jitter", "interpolation", "classification",
                                                   "empty_space_skipping", "early_termination"}));
  // Baseline, jitter, nearest, pre, pre-integration, skipping off, early termination
  // off / 0.95 / 0.999.
  ASSERT_EQ(design.configurations.size(), 9u * 2u);
  EXPECT_EQ(methodLabel(design.configurations[0]),
            "jitter off, trilinear, post-classification, skipping on, early termination 0.99");
  EXPECT_EQ(*design.configurations[2].find("jitter"), "true");
  EXPECT_EQ(*design.configurations[4].find("interpolation"), "nearest");
  EXPECT_EQ(*design.configurations[6].find("classification"), "pre");
  EXPECT_EQ(*design.configurations[8].find("classification"), "preintegrated");
  EXPECT_EQ(*design.configurations[10].find("empty_space_skipping"), "false");
  EXPECT_EQ(*design.configurations[12].find("early_termination"), "false");
  EXPECT_EQ(*design.configurations[17].find("early_termination"), "0.999");
  EXPECT_EQ(*design.configurations[17].find("step"), "0.5");
  EXPECT_EQ(defaultSteps().front(), "4");
  EXPECT_EQ(defaultSteps().back(), "0.0625");

  Scene mip;
  mip.mode = BlendMode::kMip;  // no classification or early termination factors
  EXPECT_EQ(defaultDesign(mip, {"1"}).configurations.size(), 4u);
}

TEST(Design, DescribesAssignments) {
  EXPECT_EQ(describeAssignment({"early_termination", "false"}), "early termination off");
  EXPECT_EQ(describeAssignment({"early_termination", "0.95"}), "early termination 0.95");
  EXPECT_EQ(describeAssignment({"empty_space_skipping", "true"}), "skipping on");
  EXPECT_EQ(describeAssignment({"interpolation", "nearest"}), "nearest");
  EXPECT_EQ(describeAssignment({"classification", "pre"}), "pre-classification");
  EXPECT_EQ(describeAssignment({"classification", "preintegrated"}), "pre-integration");
  EXPECT_EQ(describeAssignment({"shading", "false"}), "shading off");
  EXPECT_EQ(describeAssignment({"camera.fov_deg", "20"}), "camera.fov_deg=20");
  EXPECT_EQ(methodLabel(Configuration{{{"step", "1"}}}), "scene settings");
  EXPECT_EQ(assignmentValue({"mode", "mip"}), nlohmann::json("mip"));
  EXPECT_EQ(assignmentValue({"step", "0.5"}), nlohmann::json(0.5));
}

}  // namespace
}  // namespace voltra::app
