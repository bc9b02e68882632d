// The graphics side's scene keys: parsed, written back and parsed again to the same
// values; the refusals naming both keys where one does not apply; line files.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/geometry_json.hpp"
#include "scene/scene_json.hpp"

namespace voltra {
namespace {

using nlohmann::json;

json base() { return json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}})"); }

std::string errorOf(json document, const std::filesystem::path& base = ".") {
  try {
    parseScene(document, base);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(GeometryJson, KeysRoundTrip) {
  json document = base();
  document.merge_patch(json::parse(R"({"render_mode": "hybrid", "hybrid": {"axis": "y", "index": 3},
    "splats": {"kernel": "flat", "blend": "sorted", "size": 1.5, "reuse_arrived": false,
               "stacks": false, "budget": 65536}, "compositing": "over",
    "lines": {"polylines": [{"points": [[0, 0, 0], [1, 2, 3]], "color": [1, 0, 0, 0.5]}, {"points": [[4, 4, 4]]}],
              "width": 2, "rasterization": "bresenham", "lit": false, "diffuse_exponent": 2}})"));
  const Scene scene = parseScene(document, ".");
  EXPECT_EQ(scene.renderMode, RenderMode::kHybrid);
  EXPECT_EQ(scene.hybrid.axis, Axis::kY);
  EXPECT_EQ(scene.hybrid.index, 3);
  EXPECT_EQ(scene.splats.kernel, SplatKernel::kFlat);
  EXPECT_EQ(scene.splats.blend, SplatBlend::kSorted);
  EXPECT_FALSE(scene.splats.reuseArrived);
  EXPECT_TRUE(parseScene(base(), ".").splats.reuseArrived);
  EXPECT_FALSE(scene.splats.stacks);
  EXPECT_TRUE(parseScene(base(), ".").splats.stacks);
  EXPECT_EQ(scene.splats.budget, 65536);
  EXPECT_FALSE(parseScene(base(), ".").splats.budget);
  EXPECT_EQ(scene.compositing, GeometryCompositing::kOver);
  ASSERT_EQ(scene.lines.polylines.size(), 2u);
  EXPECT_EQ(scene.lines.segmentCount(), 1u);
  EXPECT_EQ(scene.lines.rasterization, LineMode::kBresenham);
  const Scene again = parseScene(sceneToJson(scene), ".");
  EXPECT_EQ(again.hybrid.index, 3);
  EXPECT_EQ(again.splats.size, 1.5);
  EXPECT_FALSE(again.splats.reuseArrived);
  EXPECT_FALSE(again.splats.stacks);
  EXPECT_EQ(again.splats.budget, 65536);
  EXPECT_EQ(again.lines.polylines[0].points[1], glm::dvec3(1, 2, 3));
  EXPECT_EQ(*again.lines.polylines[0].color, glm::dvec4(1, 0, 0, 0.5));
  EXPECT_FALSE(again.lines.lit);
  EXPECT_EQ(again.lines.diffuseExponent, 2.0);
}

TEST(GeometryJson, HistogramModesDrawAChartAndNeitherRaycastNorSplats) {
  const std::pair<const char*, Representation> modes[] = {{"histogram2d", Representation::kHistogram2d},
                                                          {"histogram_intensity", Representation::kHistogramIntensity},
                                                          {"histogram_gradient", Representation::kHistogramGradient}};
  for (const auto& [name, representation] : modes) {
    json document = base();
    document["render_mode"] = name;
    const Scene scene = parseScene(document, ".");
    EXPECT_FALSE(scene.hasRaycast()) << name;
    EXPECT_FALSE(scene.hasSplats()) << name;
    EXPECT_EQ(scene.histogramImage(), representation) << name;
    EXPECT_EQ(parseScene(sceneToJson(scene), ".").renderMode, scene.renderMode) << name;
    document["splats"] = {{"kernel", "flat"}};
    EXPECT_NE(errorOf(document).find("splats: applies to render_mode \"splats\" or \"hybrid\""), std::string::npos)
        << errorOf(document);
  }
  for (const char* drawn : {"raycast", "splats", "hybrid"}) {
    json document = base();
    document["render_mode"] = drawn;
    EXPECT_FALSE(parseScene(document, ".").histogramImage()) << drawn;
  }
}

TEST(GeometryJson, KeysThatDoNotApplyAreRefusedNamingBoth) {
  json splats = base();
  splats["splats"] = {{"kernel", "flat"}};
  EXPECT_NE(
      errorOf(splats).find("splats: applies to render_mode \"splats\" or \"hybrid\" (render_mode is \"raycast\")"),
      std::string::npos)
      << errorOf(splats);
  json hybrid = base();
  hybrid["render_mode"] = "splats";
  hybrid["hybrid"] = {{"index", 2}};
  EXPECT_NE(errorOf(hybrid).find("hybrid: applies to render_mode \"hybrid\""), std::string::npos);
  json mip = base();
  mip["render_mode"] = "splats";
  mip["mode"] = "mip";
  EXPECT_NE(errorOf(mip).find("mode \"mip\" does not apply to splats"), std::string::npos) << errorOf(mip);
  json oit = base();
  oit["render_mode"] = "hybrid";
  oit["splats"] = {{"blend", "weighted_oit"}};
  oit["compositing"] = "over";
  EXPECT_NE(errorOf(oit).find("splats.blend \"weighted_oit\" does not apply with compositing \"over\""),
            std::string::npos)
      << errorOf(oit);
  json reuse = base();
  reuse["render_mode"] = "splats";
  reuse["splats"] = {{"reuse_arrived", "yes"}};
  EXPECT_NE(errorOf(reuse).find("splats.reuse_arrived: expected true or false"), std::string::npos) << errorOf(reuse);
  for (const json& budget : {json(0), json(-5), json(1.5), json("many"), json(3e9)}) {
    json document = base();
    document["render_mode"] = "splats";
    document["splats"] = {{"budget", budget}};
    EXPECT_NE(errorOf(document).find("splats.budget"), std::string::npos) << budget << ": " << errorOf(document);
  }
  json width = base();
  width["lines"] = {{"polylines", json::array()}, {"width", 0}};
  EXPECT_NE(errorOf(width).find("lines.width"), std::string::npos);
}

TEST(GeometryJson, LineFilesResolveAgainstTheSceneAndColoursMayComeFromTheValues) {
  const std::filesystem::path dir = "/data/scenes";
  json document = base();
  document["lines"] = {{"file", "paths.vtk"}, {"color", "by_value"}, {"opacity", 0.25}};
  const Scene scene = parseScene(document, dir);
  ASSERT_TRUE(scene.lines.file.has_value());
  EXPECT_EQ(*scene.lines.file, dir / "paths.vtk") << "read later by io::loadSceneLines";
  EXPECT_TRUE(scene.lines.polylines.empty());
  EXPECT_TRUE(scene.lines.colorByValue);
  EXPECT_EQ(scene.lines.opacity, 0.25);
  json settings;
  writeGeometry(scene, settings);
  EXPECT_EQ(settings["lines"]["file"], (dir / "paths.vtk").string());
  EXPECT_EQ(settings["lines"]["color"], "by_value");
  document["lines"] = {{"file", "/abs/paths.csv"}};
  EXPECT_EQ(*parseScene(document, dir).lines.file, "/abs/paths.csv");
  document["lines"] = {{"file", "a.csv"}, {"color", "by_colour"}};
  EXPECT_NE(errorOf(document).find("lines.color: must be [r, g, b, a] or \"by_value\""), std::string::npos)
      << errorOf(document);
  document["lines"] = {{"file", "a.csv"}, {"opacity", 0}};
  EXPECT_NE(errorOf(document).find("lines.opacity: must be in (0, 1]"), std::string::npos) << errorOf(document);
  document["lines"] = {{"file", ""}};
  EXPECT_NE(errorOf(document).find("lines.file: must not be empty"), std::string::npos) << errorOf(document);
}

}  // namespace
}  // namespace voltra
