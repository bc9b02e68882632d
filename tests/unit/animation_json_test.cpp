// The scene key `animation`: every key parsed, written back and parsed again to the same
// values; t rounded to k / 2^24; errors naming the key at fault.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/animation_json.hpp"
#include "scene/scene_json.hpp"

namespace voltra {
namespace {

using nlohmann::json;

json withAnimation(const std::string& animation) {
  json document = json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}})");
  document["animation"] = json::parse(animation);
  return document;
}

std::string errorOf(const json& document) {
  try {
    parseScene(document, ".");
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(AnimationJson, KeysRoundTrip) {
  const json document = withAnimation(R"({"from": "volume", "to": "histogram_gradient", "t": 0.3, "degree": 3,
    "lift": 0.5, "outward": 2, "delay": {"attribute": "intensity", "order": "descending", "value": "optimal",
    "min_steps": 1000}, "ptf": {"points": [[0, 0], [0.5, 0.25], [1, 1]]}, "ptf_uniform_share": 0.2,
    "easing": "cubic", "split": "cells", "select": {"window": [0.1, 0.9], "sphere": {"centre": [1, 2, 3],
    "diameter": 4}, "box": {"min": [0, 0, 0], "max": [5, 6, 7]}}, "bins": {"intensity": 64, "gradient": 32},
    "histogram_scale": "linear", "representations": {"histogram_gradient": {"placement": {"matrix":
    [2, 0, 0, 10, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]}}}})");
  for (const Scene& scene : {parseScene(document, "."), parseScene(sceneToJson(parseScene(document, ".")), ".")}) {
    ASSERT_TRUE(scene.animation);
    const AnimationSettings& a = *scene.animation;
    EXPECT_EQ(a.to, Representation::kHistogramGradient);
    EXPECT_EQ(a.k, uint32_t(std::llround(0.3 * 16777216.0)));
    EXPECT_EQ(a.degree, 3);
    EXPECT_EQ(a.lift, 0.5);
    EXPECT_EQ(a.outward, 2.0);
    EXPECT_EQ(a.delay.attribute, DelayAttribute::kIntensity);
    EXPECT_EQ(a.delay.order, DelayOrder::kDescending);
    EXPECT_FALSE(a.delay.value.has_value());
    EXPECT_EQ(a.delay.minSteps, 1000u);
    EXPECT_EQ(a.ptf, PtfKind::kPoints);
    ASSERT_EQ(a.ptfPoints.size(), 3u);
    EXPECT_EQ(a.ptfPoints[1], glm::dvec2(0.5, 0.25));
    EXPECT_EQ(a.ptfUniformShare, 0.2);
    EXPECT_EQ(a.easing, Easing::kCubic);
    EXPECT_EQ(a.split, TransitionSplit::kCells);
    EXPECT_EQ(*a.select.window, glm::dvec2(0.1, 0.9));
    EXPECT_EQ(a.select.sphere->diameter, 4.0);
    EXPECT_EQ(a.select.box->max, glm::dvec3(5, 6, 7));
    EXPECT_EQ(a.intensityBins, 64);
    EXPECT_EQ(a.gradientBins, 32);
    EXPECT_EQ(a.histogramScale, HistogramScale::kLinear);
    const auto& m = a.placements[std::size_t(Representation::kHistogramGradient)].matrix;
    ASSERT_TRUE(m);
    EXPECT_EQ((*m)[3][0], 10.0);  // row 0, column 3: the translation
    EXPECT_EQ((*m)[1][1], 2.0);
  }
  {
    // Weight states: names for vertices, the default polygon regular on the unit circle.
    const Scene scene =
        parseScene(withAnimation(R"({"endpoints": {"representations": ["volume", "histogram2d", "histogram_gradient"],
                                        "from": "volume", "to": [0.1, -0.2]}})"),
                   ".");
    const WeightStates& states = *scene.animation->endpoints;
    ASSERT_EQ(states.polygon.size(), 3u);
    EXPECT_EQ(states.from, states.polygon[0]);
    EXPECT_NEAR(states.polygon[0].y, 1.0, 1e-15);
    EXPECT_NEAR(states.polygon[1].x, -std::sqrt(0.75), 1e-15);
    EXPECT_NEAR(states.polygon[2].y, -0.5, 1e-15);
    EXPECT_EQ(states.to, glm::dvec2(0.1, -0.2));
    EXPECT_EQ(scene.animation->histograms(),
              (std::vector<Representation>{Representation::kHistogram2d, Representation::kHistogramGradient}));
    nlohmann::json written;
    writeAnimation(scene, written);
    const Scene again = parseScene(withAnimation(written["animation"].dump()), ".");
    EXPECT_EQ(again.animation->endpoints->representations, states.representations);
    EXPECT_EQ(again.animation->endpoints->polygon, states.polygon);
    EXPECT_EQ(again.animation->endpoints->to, states.to);
  }
  // t is held as k, and k / 2^24 is what is written back.
  EXPECT_EQ(parseScene(withAnimation(R"({"t": 1})"), ".").animation->k, 1u << 24);
}

json withTrajectories(const std::string& select) {
  json document = withAnimation("{}");
  document["trajectories"] = {{"select", json::parse(select)}, {"max_lines", 9}};
  return document;
}

TEST(AnimationJson, HistogramNeighbourhoodsRoundTrip) {
  const json rectangle = withTrajectories(R"({"histogram": {"rectangle": {"min": [0.1, 0.2], "max": [0.5, 0.75]}}})");
  for (const Scene& scene : {parseScene(rectangle, "."), parseScene(sceneToJson(parseScene(rectangle, ".")), ".")}) {
    const auto& region = scene.animation->trajectories->select.histogram;
    ASSERT_TRUE(region);
    const auto* r = std::get_if<HistogramRectangle>(&*region);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->min, glm::dvec2(0.1, 0.2));
    EXPECT_EQ(r->max, glm::dvec2(0.5, 0.75));
  }
  const json disc = withTrajectories(R"({"histogram": {"disc": {"centre": [0.3, 0.4], "radius": 0.125}},
    "window": [0, 1]})");
  for (const Scene& scene : {parseScene(disc, "."), parseScene(sceneToJson(parseScene(disc, ".")), ".")}) {
    const VoxelSelection& select = scene.animation->trajectories->select;
    ASSERT_TRUE(select.histogram);
    const auto* d = std::get_if<HistogramDisc>(&*select.histogram);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->centre, glm::dvec2(0.3, 0.4));
    EXPECT_EQ(d->radius, 0.125);
    EXPECT_TRUE(select.window);
  }
}

// trajectories.highlight: true gives the default tint, false none, an object its colour and
// strength; written back as the object.
TEST(AnimationJson, NeighbourhoodHighlightsRoundTripAndRefuseOutOfRangeValues) {
  json tinted = withTrajectories(R"({"window": [0, 1]})");
  tinted["trajectories"]["highlight"] = {{"color", {0.25, 0.5, 1}}, {"strength", 0.3}};
  for (const Scene& scene : {parseScene(tinted, "."), parseScene(sceneToJson(parseScene(tinted, ".")), ".")}) {
    const auto& highlight = scene.animation->trajectories->highlight;
    ASSERT_TRUE(highlight);
    EXPECT_EQ(highlight->color, glm::dvec3(0.25, 0.5, 1.0));
    EXPECT_EQ(highlight->strength, 0.3);
  }
  json byDefault = withTrajectories(R"({"window": [0, 1]})");
  byDefault["trajectories"]["highlight"] = true;
  EXPECT_EQ(parseScene(byDefault, ".").animation->trajectories->highlight, NeighbourhoodHighlight{});
  byDefault["trajectories"]["highlight"] = false;
  EXPECT_FALSE(parseScene(byDefault, ".").animation->trajectories->highlight);
  EXPECT_FALSE(parseScene(withTrajectories(R"({"window": [0, 1]})"), ".").animation->trajectories->highlight);
  const auto refusal = [](const json& highlight) {
    json document = withTrajectories(R"({"window": [0, 1]})");
    document["trajectories"]["highlight"] = highlight;
    return errorOf(document);
  };
  EXPECT_NE(refusal({{"color", {0, 0, 2}}}).find("trajectories.highlight.color: must lie in [0, 1]"),
            std::string::npos);
  EXPECT_NE(refusal({{"strength", -0.5}}).find("trajectories.highlight.strength: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(refusal({{"colour", {0, 0, 1}}}).find("trajectories.highlight.colour"), std::string::npos);
  EXPECT_NE(refusal("yes").find("trajectories.highlight"), std::string::npos);
}

TEST(AnimationJson, HistogramNeighbourhoodErrorsNameTheKey) {
  const auto contains = [](const std::string& select, const std::string& key) {
    const std::string error = errorOf(withTrajectories(select));
    EXPECT_NE(error.find(key), std::string::npos) << "error \"" << error << "\" for " << select;
  };
  contains(R"({"histogram": {}})", "trajectories.select.histogram");
  contains(R"({"histogram": {"rectangle": {"min": [0, 0], "max": [1, 1]}, "disc": {"centre": [0, 0], "radius": 1}}})",
           "trajectories.select.histogram");
  contains(R"({"histogram": {"rectangle": {"min": [0, 0]}}})", "trajectories.select.histogram.rectangle.max");
  contains(R"({"histogram": {"rectangle": {"min": [0.5, 0], "max": [0.4, 1]}}})",
           "trajectories.select.histogram.rectangle.min");
  contains(R"({"histogram": {"rectangle": {"min": [0, 0, 0], "max": [1, 1]}}})",
           "trajectories.select.histogram.rectangle.min");
  contains(R"({"histogram": {"disc": {"centre": [0.5, 0.5], "radius": 0}}})",
           "trajectories.select.histogram.disc.radius");
  contains(R"({"histogram": {"disc": {"radius": 0.1}}})", "trajectories.select.histogram.disc.centre");
  contains(R"({"histogram": {"disc": {"centre": [0.5, 0.5], "radius": 0.1, "r": 1}}})",
           "trajectories.select.histogram.disc.r: unknown key");
  contains(R"({"histogram": {"square": {}}})", "trajectories.select.histogram");
  EXPECT_NE(errorOf(withAnimation(R"({"select": {"histogram": {"disc": {"centre": [0, 0], "radius": 1}}}})"))
                .find("animation.select.histogram"),
            std::string::npos);
}

TEST(AnimationJson, ErrorsNameTheKey) {
  const auto contains = [](const std::string& animation, const std::string& key) {
    const std::string error = errorOf(withAnimation(animation));
    EXPECT_NE(error.find(key), std::string::npos) << "error \"" << error << "\" for " << animation;
  };
  contains(R"({"t": 1.5})", "animation.t");
  contains(R"({"degree": 4})", "animation.degree");
  contains(R"({"delay": {"value": "fast"}})", "animation.delay.value");
  contains(R"({"delay": {"value": -1}})", "animation.delay.value");
  contains(R"({"delay": {"speed": 1}})", "animation.delay.speed: unknown key");
  contains(R"({"delay": {"attribute": "w"}})", "animation.delay.attribute");
  contains(R"({"ptf": "smooth"})", "animation.ptf");
  contains(R"({"ptf": {"points": [[0, 0], 1]}})", "animation.ptf.points[1]");
  contains(R"({"ptf_uniform_share": 2})", "animation.ptf_uniform_share");
  contains(R"({"select": {"sphere": {"centre": [0, 0, 0]}}})", "animation.select.sphere.diameter");
  contains(R"({"select": {"box": {"min": [0, 0, 0]}}})", "animation.select.box.max");
  contains(R"({"bins": {"intensity": 0}})", "animation.bins.intensity");
  contains(R"({"representations": {"histogram2d": {"placement": "left"}}})",
           "animation.representations.histogram2d.placement");
  contains(R"({"representations": {"histogram2d": {"placement": {"matrix": [1, 2]}}}})",
           "animation.representations.histogram2d.placement.matrix");
  contains(R"({"from": "histogram2d", "to": "histogram2d"})", "animation.to");
  contains(R"({"from": "histogram2d", "to": "histogram_intensity"})", "animation.from");
  contains(R"({"speed": 2})", "animation.speed: unknown key");
  const std::string three = R"("representations": ["volume", "histogram2d", "histogram_intensity"])";
  contains(R"({"endpoints": {"representations": ["volume", "histogram2d"], "from": [0, 0], "to": [0, 0]}})",
           "animation.endpoints.representations");
  contains(R"({"endpoints": {"representations": ["volume", "volume", "histogram2d"], "from": [0, 0], "to": [0, 0]}})",
           "animation.endpoints.representations[1]");
  contains("{\"endpoints\": {" + three + R"(, "polygon": [[0, 0], [1, 0]], "from": [0, 0], "to": [0, 0]}})",
           "animation.endpoints.polygon");
  contains("{\"endpoints\": {" + three + R"(, "from": "histogram_gradient", "to": [0, 0]}})",
           "animation.endpoints.from");
  contains("{\"endpoints\": {" + three + R"(, "from": [0, 0]}})", "animation.endpoints.to: missing");
  contains("{\"to\": \"histogram2d\", \"endpoints\": {" + three + R"(, "from": [0, 0], "to": [0, 0]}})",
           "animation.endpoints");
  json mip = withAnimation("{}");
  mip["mode"] = "mip";
  EXPECT_NE(errorOf(mip).find("composite"), std::string::npos);
}

}  // namespace
}  // namespace voltra
