// The viewer's neighbourhood edits (view/neighbourhood_edits.hpp), their scripted events,
// and the 2D histogram panel's data (view/histogram_view.hpp): each replaces
// trajectories.select, and the highlighted bins hold the neighbourhood's voxels.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/scene_json.hpp"
#include "view/histogram_view.hpp"
#include "view/neighbourhood_edits.hpp"
#include "view/script.hpp"
#include "volume/generate.hpp"

namespace voltra::view {
namespace {

Scene transitionScene() {
  const nlohmann::json document = {{"volume", {{"generate", "blobs"}, {"size", {12, 10, 8}}}},
                                   {"animation", {{"to", "histogram2d"}}},
                                   {"trajectories", {{"select", {{"window", {0, 1}}}}}}};
  return parseScene(document, ".");
}

TEST(ViewNeighbourhood, DragsGiveRectanglesAndDiscs) {
  const HistogramRegion dragged = draggedRegion({0.7, 0.1}, {0.2, 0.4}, false);
  const auto* rectangle = std::get_if<HistogramRectangle>(&dragged);
  ASSERT_NE(rectangle, nullptr);
  EXPECT_EQ(rectangle->min, glm::dvec2(0.2, 0.1));
  EXPECT_EQ(rectangle->max, glm::dvec2(0.7, 0.4));
  const HistogramRegion disc = draggedRegion({0.5, 0.5}, {0.8, 0.9}, true);
  ASSERT_TRUE(std::holds_alternative<HistogramDisc>(disc));
  EXPECT_DOUBLE_EQ(std::get<HistogramDisc>(disc).radius, 0.5);
}

TEST(ViewNeighbourhood, APickedNeighbourhoodIsHighlightedAndTheHighlightToggles) {
  Scene scene = parseScene(nlohmann::json{{"volume", {{"generate", "blobs"}, {"size", {12, 10, 8}}}},
                                          {"animation", {{"to", "histogram2d"}}}},
                           ".");
  EXPECT_THROW(setHighlight(scene, true), Error);  // no neighbourhood yet
  selectSphere(scene, {1, 2, 3}, 4.0);
  ASSERT_TRUE(scene.animation->trajectories);
  EXPECT_EQ(scene.animation->trajectories->highlight, NeighbourhoodHighlight{});
  setHighlight(scene, false);
  EXPECT_FALSE(scene.animation->trajectories->highlight);
  scene.animation->trajectories->highlight = NeighbourhoodHighlight{{0, 1, 0}, 0.25};
  setHighlight(scene, true);  // keeps the scene's tint
  EXPECT_EQ(scene.animation->trajectories->highlight->strength, 0.25);
  Scene kept = transitionScene();  // trajectories of its own, without a highlight: a pick keeps it off
  selectSphere(kept, {1, 2, 3}, 4.0);
  EXPECT_FALSE(kept.animation->trajectories->highlight);
}

TEST(ViewNeighbourhood, EditsReplaceTheSelection) {
  Scene scene = transitionScene();
  selectHistogramRegion(scene, HistogramDisc{{0.5, 0.5}, 0.25});
  const VoxelSelection& select = scene.animation->trajectories->select;
  EXPECT_FALSE(select.window);
  ASSERT_TRUE(select.histogram);
  selectSphere(scene, {1, 2, 3}, 4.0);
  EXPECT_FALSE(scene.animation->trajectories->select.histogram);
  ASSERT_TRUE(scene.animation->trajectories->select.sphere);
  EXPECT_EQ(scene.animation->trajectories->select.sphere->diameter, 4.0);
  EXPECT_THROW(selectSphere(scene, {1, 2, 3}, 0.0), Error);
  EXPECT_THROW(selectHistogramRegion(scene, HistogramDisc{{0.5, 0.5}, 0.0}), Error);
  Scene plain = parseScene(nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}})"), ".");
  EXPECT_THROW(selectSphere(plain, {1, 2, 3}, 1.0), Error);
  // A scene with animation but no trajectories gains them, with their defaults.
  Scene bare = parseScene(
      nlohmann::json::parse(R"({"volume": {"generate": "sphere", "size": [8, 8, 8]}, "animation": {}})"), ".");
  selectHistogramRegion(bare, HistogramRectangle{{0, 0}, {1, 1}});
  ASSERT_TRUE(bare.animation->trajectories);
  EXPECT_EQ(bare.animation->trajectories->maxLines, TrajectorySettings{}.maxLines);
}

TEST(ViewNeighbourhood, HighlightedBinsHoldTheNeighbourhood) {
  Scene scene = transitionScene();
  const Volume volume = generateVolume("blobs", {12, 10, 8}, 1.0, scene.volume.type);
  resolveDefaults(scene, volume);
  selectHistogramRegion(scene, HistogramRectangle{{0.0, 0.0}, {1.0, 1.0}});
  const anim::VoxelAttributes attributes = viewedAttributes(scene, volume);
  ASSERT_FALSE(attributes.voxels.empty());
  const HistogramView all = histogramView(scene, volume, attributes, 16, 8);
  EXPECT_EQ(all.neighbours, all.counts);  // the whole square holds every voxel
  EXPECT_EQ(all.neighbourhood, attributes.voxels.size());
  EXPECT_EQ(all.intensityRange, *scene.window);
  // An intensity band of whole display bins: exactly those columns light up.
  selectHistogramRegion(scene, HistogramRectangle{{0.25, 0.0}, {0.5 - 1e-9, 1.0}});
  const HistogramView band = histogramView(scene, volume, attributes, 16, 8);
  for (int row = 0; row < 8; ++row) {
    for (int column = 0; column < 16; ++column) {
      const std::size_t bin = std::size_t(column + 16 * row);
      EXPECT_EQ(band.neighbours[bin], column >= 4 && column < 8 ? band.counts[bin] : 0u) << column << " " << row;
    }
  }
}

TEST(ViewScript, NeighbourhoodEventsParse) {
  const auto events = parseScript(nlohmann::json::parse(R"({"events": [
      {"histogram_rectangle": [0.1, 0.2, 0.3, 0.4]}, {"histogram_disc": [0.5, 0.6, 0.1]}, {"pick": [10, 20, 3]}]})"));
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, ScriptEvent::Kind::kHistogramRectangle);
  EXPECT_EQ(events[0].region, glm::dvec4(0.1, 0.2, 0.3, 0.4));
  EXPECT_EQ(events[1].kind, ScriptEvent::Kind::kHistogramDisc);
  EXPECT_EQ(events[1].region.z, 0.1);
  EXPECT_EQ(events[2].kind, ScriptEvent::Kind::kPick);
  EXPECT_EQ(events[2].amount, glm::dvec2(10, 20));
  EXPECT_EQ(events[2].factor, 3.0);
  EXPECT_EQ(describe(events[2]), "event 2 (pick)");
  const auto refused = [](const char* text) {
    try {
      parseScript(nlohmann::json::parse(text));
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(R"({"events": [{"histogram_rectangle": [0.5, 0, 0.4, 1]}]})").substr(0, 32),
            "event 0 (histogram_rectangle): [");
  EXPECT_EQ(refused(R"({"events": [{"histogram_disc": [0.5, 0.5, 0]}]})"),
            "event 0 (histogram_disc): the radius must be positive, got 0");
  EXPECT_EQ(refused(R"({"events": [{"pick": [1, 2]}]})").substr(0, 16), "event 0 (pick): ");
}

}  // namespace
}  // namespace voltra::view
