// The viewer's transfer-function edits, histograms, display pixels and scripts
// (apps/voltra/view): each against what is counted or written out in the test.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/output_precision.hpp"
#include "view/change_paths.hpp"
#include "view/display_pixels.hpp"
#include "view/script.hpp"
#include "view/transfer_edits.hpp"
#include "view/value_bins.hpp"

namespace voltra::view {
namespace {

TransferFunction threePoints() {
  return TransferFunction({{0.0, {0, 0, 0, 0}}, {0.5, {1, 0, 0, 0.5}}, {1.0, {1, 1, 1, 1}}});
}

// The rendering panel's hint line: the step takes a change path, every other setting it
// edits (interpolation, classification, shading, the light, gradient opacity, jitter, mode)
// rebuilds the renderers.
TEST(ViewChangePaths, TheRenderingPanelsSettingsRebuildExceptTheStep) {
  const Scene base;
  Scene step = base;
  step.step = 0.25;
  EXPECT_TRUE(sameExceptChangePaths(base, step));
  Scene window = base;
  window.window = glm::dvec2(10.0, 20.0);
  EXPECT_TRUE(sameExceptChangePaths(base, window));
  const auto rebuilds = [&](auto edit) {
    Scene next = base;
    edit(next);
    return !sameExceptChangePaths(base, next);
  };
  EXPECT_TRUE(rebuilds([](Scene& s) { s.interpolation = Interpolation::kNearest; }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.classification = Classification::kPreintegrated; }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.light.type = LightType::kDirectional; }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.light.direction = glm::normalize(glm::dvec3(1.0, 0.0, 1.0)); }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.gradientOpacity = 2.0; }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.shading.enabled = true; }));
  // The coefficients count where shading is on (the panel shows them only then).
  Scene shaded = base, shinier = base;
  shaded.shading.enabled = shinier.shading.enabled = true;
  shinier.shading.ks = 0.9;
  EXPECT_FALSE(sameExceptChangePaths(shaded, shinier));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.jitter = true; }));
  EXPECT_TRUE(rebuilds([](Scene& s) { s.mode = BlendMode::kMip; }));
}

TEST(ViewTransferEdits, AddedPointsTakeTheirPlaceByValue) {
  TransferFunction f = threePoints();
  EXPECT_EQ(addPoint(f, {0.25, {0, 1, 0, 0.1}}), 1u);
  EXPECT_EQ(addPoint(f, {0.5, {0, 0, 1, 0.2}}), 3u);  // after the point of equal value: a jump
  ASSERT_EQ(f.points().size(), 5u);
  EXPECT_DOUBLE_EQ(f.points()[1].value, 0.25);
  EXPECT_EQ(f.points()[3].rgba, glm::dvec4(0, 0, 1, 0.2));
  EXPECT_THROW(addPoint(f, {1.5, {0, 0, 0, 0}}), Error);
  EXPECT_EQ(f.points().size(), 5u);  // a refused edit leaves the function as it was
}

TEST(ViewTransferEdits, MovedPointsStayBetweenTheirNeighbours) {
  TransferFunction f = threePoints();
  movePoint(f, 1, 0.7, 0.25);
  EXPECT_DOUBLE_EQ(f.points()[1].value, 0.7);
  EXPECT_EQ(f.points()[1].rgba, glm::dvec4(1, 0, 0, 0.25));
  movePoint(f, 1, 1.4, 2.0);
  EXPECT_DOUBLE_EQ(f.points()[1].value, 1.0);
  EXPECT_DOUBLE_EQ(f.points()[1].rgba.a, 1.0);
  movePoint(f, 0, -3.0, -1.0);
  EXPECT_DOUBLE_EQ(f.points()[0].value, 0.0);
  EXPECT_DOUBLE_EQ(f.points()[0].rgba.a, 0.0);
  EXPECT_THROW(movePoint(f, 3, 0.5, 0.5), Error);
}

TEST(ViewTransferEdits, RecolourKeepsOpacityAndDeleteKeepsTwoPoints) {
  TransferFunction f = threePoints();
  recolourPoint(f, 1, {0.1, 0.2, 0.3});
  EXPECT_EQ(f.points()[1].rgba, glm::dvec4(0.1, 0.2, 0.3, 0.5));
  deletePoint(f, 1);
  ASSERT_EQ(f.points().size(), 2u);
  EXPECT_DOUBLE_EQ(f.points()[1].value, 1.0);
  EXPECT_THROW(deletePoint(f, 0), Error);
  EXPECT_THROW(recolourPoint(f, 0, {2.0, 0.0, 0.0}), Error);
}

TEST(ViewValueBins, CountsEveryVoxelInItsBinAndOverAWindow) {
  Volume volume({10, 1, 1}, VoxelType::kFloat32);
  const double values[] = {0, 1, 1, 2, 3, 5, 5, 5, 9, 10};
  for (std::size_t i = 0; i < 10; ++i) volume.setRawValue(i, values[i]);
  const ValueBins bins = binValues(volume, 5);  // [0,2) [2,4) [4,6) [6,8) [8,10]
  EXPECT_DOUBLE_EQ(bins.lo, 0.0);
  EXPECT_DOUBLE_EQ(bins.hi, 10.0);
  EXPECT_EQ(bins.counts, (std::vector<std::uint64_t>{3, 2, 3, 0, 2}));
  // Window [2, 6) in 2 bins: fine bins centred at 3 and 5.
  EXPECT_EQ(windowedCounts(bins, {2.0, 6.0}, 2), (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(windowedCounts(bins, {6.0, 2.0}, 2), (std::vector<double>{0.0, 0.0}));
}

TEST(ViewDisplayPixels, RoundAsAPngStoresTheValues) {
  std::vector<float> rgba;
  for (int i = 0; i <= 1000; ++i) rgba.push_back(float(i) / 800.0f - 0.1f);
  while (rgba.size() % 4 != 0) rgba.push_back(0.0f);
  const int pixels = int(rgba.size() / 4);
  const DisplayPixels shown = toDisplayPixels(pixels, 1, rgba);
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    const long expected = i % 4 == 3 ? 255 : std::lround(writtenValue(rgba[i], OutputPrecision::kEightBit) * 255.0);
    ASSERT_EQ(long(shown.rgba[i]), expected) << "value " << rgba[i];
  }
  EXPECT_THROW(toDisplayPixels(pixels + 1, 1, rgba), Error);
}

TEST(ViewDisplayPixels, TheRunningMeanIsTheMeanOfTheFrames) {
  std::vector<float> mean{1.0f, 0.0f};
  accumulate(mean, 1, std::vector<float>{0.0f, 1.0f});
  accumulate(mean, 2, std::vector<float>{0.5f, 0.5f});
  EXPECT_FLOAT_EQ(mean[0], 0.5f);
  EXPECT_FLOAT_EQ(mean[1], 0.5f);
}

TEST(ViewScript, EventsParseWithTheirAmounts) {
  const auto events = parseScript(nlohmann::json::parse(R"({"events": [
      {"orbit": [2, -1], "frames": 30}, {"view": "-y"}, {"set": {"step": 0.25}},
      {"move_point": [1, 0.4, 0.2]}, {"still": true}, {"screenshot": "a.png"}, {"resize": [64, 48]},
      {"view": "inferior"}, {"border": "previous"}]})"));
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::kOrbit);
  EXPECT_EQ(events[0].frames, 30);
  EXPECT_EQ(events[0].amount, glm::dvec2(2, -1));
  EXPECT_EQ(events[1].view, AxisView::kMinusY);
  EXPECT_EQ(events[1].patientView, std::nullopt);
  EXPECT_EQ(events[7].kind, ScriptEvent::Kind::kView);
  EXPECT_EQ(events[7].patientView, PatientView::kInferior);
  EXPECT_EQ(events[8].kind, ScriptEvent::Kind::kBorder);
  EXPECT_EQ(events[8].direction, -1);
  EXPECT_EQ(describe(events[8]), "event 8 (border)");
  EXPECT_EQ(events[2].settings["step"], 0.25);
  EXPECT_EQ(events[3].index, 1u);
  EXPECT_DOUBLE_EQ(events[3].point.rgba.a, 0.2);
  EXPECT_EQ(events[5].path, "a.png");
  EXPECT_EQ(describe(events[6]), "event 6 (resize)");
}

TEST(ViewScript, BadEventsAreRefusedNamingTheEvent) {
  auto message = [](const char* text) {
    try {
      parseScript(nlohmann::json::parse(text));
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(R"({"events": [{"orbit": [1, 0]}, {"spin": 3}]})"),
            "event 1: unknown action 'spin' (docs/viewer.md lists the actions)");
  EXPECT_EQ(message(R"({"events": [{"orbit": [1, 0], "zoom": 2}]})"),
            "event 0: two actions ('orbit' and 'zoom'); one per event");
  EXPECT_EQ(message(R"({"events": [{"view": "+w"}]})"),
            "event 0 (view): expected one of \"+x\", \"-x\", \"+y\", \"-y\", \"+z\", \"-z\", \"anterior\", "
            "\"posterior\", \"left\", \"right\", \"superior\", \"inferior\", got \"+w\"");
  EXPECT_EQ(message(R"({"events": [{"border": 1}]})"), "event 0 (border): expected \"next\" or \"previous\", got 1");
  EXPECT_EQ(message(R"({"events": [{"still": true, "frames": 3}]})"),
            "event 0 (still): only orbit, pan and zoom take frames");
  EXPECT_EQ(message(R"({"events": [{"move_point": [1.5, 0, 0]}]})"),
            "event 0 (move_point): a point index is a whole number from 0, got 1.5");
  EXPECT_EQ(message(R"({"events": [{"orbit": [1, 0]}], "extra": 1})").substr(0, 20), "expected an object {");
}

}  // namespace
}  // namespace voltra::view
