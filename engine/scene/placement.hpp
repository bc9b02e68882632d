// Where a transition's representations sit in the world, as 4x4 matrices from their local
// frames (anim/representation.hpp describes the frames): the volume by its own geometry, a
// histogram beside it unless the scene gives a matrix. In scene/, because the default
// camera frames the histograms too.
#pragma once

#include <glm/glm.hpp>

#include "scene/animation_settings.hpp"
#include "scene/framing.hpp"
#include "volume/volume.hpp"

namespace voltra {

// Index coordinates -> world: origin + direction * (p * spacing).
glm::dmat4 volumePlacement(const Volume& volume);

// The default histogram placement: a square as tall as the volume's world bounding box
// (the largest of its extents), upright (local y = world +y), facing +z, beside the box on
// its +x side with a gap of a tenth of the square, its bottom at the box's bottom and its
// plane through the box's centre.
glm::dmat4 besideVolume(const Volume& volume);

// The placement of `representation`: the volume's own, the scene's matrix, or besideVolume
// (the n-th of a transition's histograms moved n x 1.1 squares along +x).
glm::dmat4 placementOf(const Volume& volume, const AnimationSettings& settings, Representation representation);

// The world corners of a histogram's unit square lifted by [0, lift] along its local z.
BoxCorners placedSquareCorners(const glm::dmat4& placement, double lift);

}  // namespace voltra
