// The viewer's edits of the trajectories' neighbourhood (trajectories.select): a rectangle
// or disc dragged on the 2D histogram, or a sphere centred where a click meets the volume.
// Each replaces the neighbourhood; a scene without `animation` has none to edit (an error).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace voltra::view {

// A drag on the 2D histogram from `from` to `to`, normalized coordinates: the rectangle
// they span, or (disc) the disc about `from` through `to`.
HistogramRegion draggedRegion(glm::dvec2 from, glm::dvec2 to, bool disc);

// trajectories.select becomes `region` alone (trajectories with their defaults where the
// scene has none, highlighted: a neighbourhood picked in the viewer is seen in the volume
// too). Fails for a disc of radius 0 or an inverted rectangle.
void selectHistogramRegion(Scene& scene, const HistogramRegion& region);

// trajectories.select becomes the sphere alone. Fails for a diameter <= 0.
void selectSphere(Scene& scene, glm::dvec3 centre, double diameter);

// trajectories.highlight on (the scene's tint, else the default) or off; a scene without
// trajectories has no neighbourhood to highlight (an error).
void setHighlight(Scene& scene, bool on);

}  // namespace voltra::view
