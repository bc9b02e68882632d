// Where in a volume samples can contribute to the picture: the box around the occupied
// parts of the bricks a skip plan keeps, and the contributing cells inside it. The default
// camera frames them, so that an object in a large box fills the frame.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"
#include "volume/volume.hpp"

namespace voltra {

// An index-space box, [lo, hi) in voxels.
struct IndexBounds {
  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
};

struct ContributingRegion {
  IndexBounds bounds;  // around every resident brick's occupancy parts, within the volume
  // The cells (8^3 voxels) that can contribute, each clipped to `bounds`: a rounded object
  // reaches its box's faces but not its corners, and these say where it does. Empty where
  // there are more than kMaxRegionCells (the bounds stand for them).
  std::vector<IndexBounds> cells;
};
constexpr std::size_t kMaxRegionCells = std::size_t(1) << 16;

// The box around every resident brick's occupancy parts, within the volume; nullopt when
// no brick is resident.
std::optional<IndexBounds> occupiedBounds(const BrickLayout& layout, const BrickPlan& plan);

// Plans `volume` in 32^3 bricks of 8^3 cells for `criteria` (composite boxes tightened to
// dual cells, as the renderer does): the region, or nullopt when nothing contributes; the
// whole volume, without cells, for a rule that skips nothing (kNever).
std::optional<ContributingRegion> contributingRegion(const Volume& volume, const SkipCriteria& criteria);

}  // namespace voltra
