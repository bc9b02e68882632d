// Which tiles of the image the raycaster runs: those whose pixel-centre rays may meet a
// box where samples can contribute (the resident bricks, or the volume's box). The other
// tiles show the background, cleared before the dispatch. Worth it on lavapipe, where a
// group of 8 rays that all miss still runs the shader's straight-line code in full (an
// `if` only masks lanes): a 256^2 view whose rays all miss costs 4 ms against 0.3 ms for
// a dispatch that only writes its pixels. Pure CPU and conservative: a tile is left out
// only when no pixel centre in it, with a pixel's margin, projects into any box.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/ray_geometry.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"

namespace voltra::render {

struct IndexBox {
  glm::dvec3 lo{0.0};  // index space
  glm::dvec3 hi{0.0};
};

struct TileSet {
  glm::ivec2 tileSize{8, 8};
  glm::ivec2 grid{0};           // tiles per axis
  std::vector<uint32_t> tiles;  // packTile(x, y) of each tile to run, row by row
  std::size_t total() const { return std::size_t(grid.x) * grid.y; }
  bool complete() const { return tiles.size() == total(); }
};

// The shader's encoding of a tile: x in the low 16 bits, y in the high.
uint32_t packTile(glm::ivec2 tile);
glm::ivec2 tileGrid(glm::ivec2 imageSize, glm::ivec2 tileSize);

// The boxes of the bricks a ray may take samples in: resident bricks, each cut to its
// occupancy box when `occupancy` (composite). A ray that crosses none of them ends as a
// ray that misses the volume. Merged into blocks of 2^k bricks per axis when there are
// more than `maxBoxes`, so that per-frame projection stays cheap for large volumes.
std::vector<IndexBox> residentBrickBoxes(const BrickLayout& layout, const BrickPlan& plan, bool occupancy,
                                         std::size_t maxBoxes = 4096);

// Every tile of the image, and the tiles of `set`'s grid it does not hold (the ones the
// raycaster leaves to the clear: the geometry layer is composited there).
TileSet allTiles(glm::ivec2 imageSize, glm::ivec2 tileSize);
TileSet missingTiles(const TileSet& set);

// The tiles to run for this camera.
TileSet visibleTiles(const RayGeometry& geometry, glm::ivec2 imageSize, glm::ivec2 tileSize,
                     std::span<const IndexBox> boxes);

}  // namespace voltra::render
