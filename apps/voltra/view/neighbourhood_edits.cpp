#include "view/neighbourhood_edits.hpp"

#include "core/error.hpp"

namespace voltra::view {
namespace {

TrajectorySettings& trajectoriesOf(Scene& scene) {
  if (!scene.animation) fail("trajectories: the neighbourhood's curves are a transition's; the scene has no animation");
  if (!scene.animation->trajectories)
    scene.animation->trajectories = TrajectorySettings{.highlight = NeighbourhoodHighlight{}};
  return *scene.animation->trajectories;
}

}  // namespace

HistogramRegion draggedRegion(glm::dvec2 from, glm::dvec2 to, bool disc) {
  if (disc) return HistogramDisc{from, glm::length(to - from)};
  return HistogramRectangle{glm::min(from, to), glm::max(from, to)};
}

void selectHistogramRegion(Scene& scene, const HistogramRegion& region) {
  if (const auto* disc = std::get_if<HistogramDisc>(&region); disc && !(disc->radius > 0.0))
    fail("trajectories.select.histogram.disc.radius: must be > 0, got ", disc->radius);
  if (const auto* rectangle = std::get_if<HistogramRectangle>(&region);
      rectangle && !glm::all(glm::lessThanEqual(rectangle->min, rectangle->max)))
    fail("trajectories.select.histogram.rectangle.min: must not exceed max on either axis");
  TrajectorySettings& trajectories = trajectoriesOf(scene);
  trajectories.select = VoxelSelection{};
  trajectories.select.histogram = region;
}

void selectSphere(Scene& scene, glm::dvec3 centre, double diameter) {
  if (!(diameter > 0.0)) fail("trajectories.select.sphere.diameter: must be > 0 (world units), got ", diameter);
  TrajectorySettings& trajectories = trajectoriesOf(scene);
  trajectories.select = VoxelSelection{};
  trajectories.select.sphere = VoxelSelection::Sphere{centre, diameter};
}

void setHighlight(Scene& scene, bool on) {
  if (!scene.animation || !scene.animation->trajectories)
    fail("trajectories.highlight: the scene selects no neighbourhood (trajectories.select) to highlight");
  std::optional<NeighbourhoodHighlight>& highlight = scene.animation->trajectories->highlight;
  if (!on) {
    highlight.reset();
  } else if (!highlight) {
    highlight = NeighbourhoodHighlight{};
  }
}

}  // namespace voltra::view
