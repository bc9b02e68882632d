#include "render/screen_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace voltra::render {
namespace {

std::vector<IndexBox> mergeIntoBlocks(const BrickLayout& layout, const std::vector<IndexBox>& boxOfBrick,
                                      const std::vector<uint8_t>& present, int blockBricks) {
  const glm::ivec3 blocks = (layout.grid + blockBricks - 1) / blockBricks;
  std::vector<IndexBox> merged(std::size_t(blocks.x) * blocks.y * blocks.z);
  std::vector<uint8_t> used(merged.size(), 0);
  for (std::size_t b = 0; b < boxOfBrick.size(); ++b) {
    if (!present[b]) continue;
    const glm::ivec3 block = layout.brickCoord(b) / blockBricks;
    const std::size_t i =
        std::size_t(block.x) + std::size_t(blocks.x) * (std::size_t(block.y) + std::size_t(blocks.y) * block.z);
    if (!used[i]) {
      merged[i] = boxOfBrick[b];
      used[i] = 1;
    } else {
      merged[i].lo = glm::min(merged[i].lo, boxOfBrick[b].lo);
      merged[i].hi = glm::max(merged[i].hi, boxOfBrick[b].hi);
    }
  }
  std::vector<IndexBox> out;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    if (used[i]) out.push_back(merged[i]);
  }
  return out;
}

}  // namespace

uint32_t packTile(glm::ivec2 tile) { return uint32_t(tile.x) | (uint32_t(tile.y) << 16); }

glm::ivec2 tileGrid(glm::ivec2 imageSize, glm::ivec2 tileSize) { return (imageSize + tileSize - 1) / tileSize; }

TileSet allTiles(glm::ivec2 imageSize, glm::ivec2 tileSize) {
  TileSet set{.tileSize = tileSize, .grid = tileGrid(imageSize, tileSize)};
  for (int y = 0; y < set.grid.y; ++y) {
    for (int x = 0; x < set.grid.x; ++x) set.tiles.push_back(packTile({x, y}));
  }
  return set;
}

TileSet missingTiles(const TileSet& set) {
  std::vector<uint8_t> present(set.total(), 0);
  for (uint32_t packed : set.tiles) present[std::size_t(packed >> 16) * set.grid.x + (packed & 0xffffu)] = 1;
  TileSet missing{.tileSize = set.tileSize, .grid = set.grid};
  for (int y = 0; y < set.grid.y; ++y) {
    for (int x = 0; x < set.grid.x; ++x) {
      if (!present[std::size_t(y) * set.grid.x + x]) missing.tiles.push_back(packTile({x, y}));
    }
  }
  return missing;
}

std::vector<IndexBox> residentBrickBoxes(const BrickLayout& layout, const BrickPlan& plan, bool occupancy,
                                         std::size_t maxBoxes) {
  const std::size_t count = layout.brickCount();
  if (plan.resident.size() != count) fail("brick plan of ", plan.resident.size(), " bricks for a layout of ", count);
  std::vector<IndexBox> boxOfBrick(count);
  for (std::size_t b = 0; b < count; ++b) {
    if (!plan.resident[b]) continue;
    const glm::dvec3 origin = glm::dvec3(layout.brickCoord(b) * layout.brickSize);
    const glm::dvec3 brickEnd = glm::min(origin + double(layout.brickSize), glm::dvec3(layout.volumeDims));
    if (occupancy) {
      const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]);
      boxOfBrick[b] = {origin + 0.5 * glm::dvec3(box.lo), glm::min(origin + 0.5 * glm::dvec3(box.hi), brickEnd)};
    } else {
      boxOfBrick[b] = {origin, brickEnd};
    }
  }
  int blockBricks = 1;
  std::vector<IndexBox> boxes = mergeIntoBlocks(layout, boxOfBrick, plan.resident, blockBricks);
  while (boxes.size() > maxBoxes && blockBricks < 1 << 20) {
    blockBricks *= 2;
    boxes = mergeIntoBlocks(layout, boxOfBrick, plan.resident, blockBricks);
  }
  return boxes;
}

namespace {

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Convex hull of `points` (sorted in place) into `hull`, counter-clockwise in a y-up sense
// (monotone chain); collinear points dropped. Buffers are the caller's: this runs per box
// per frame.
void convexHull(std::vector<glm::dvec2>& points, std::vector<glm::dvec2>& hull) {
  std::sort(points.begin(), points.end(),
            [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
}

// Does the rectangle [lo, hi] meet the convex polygon? Separating axes: the rectangle's
// (checked by the caller through the polygon's bounds) and the polygon's edge normals.
bool rectangleMeetsHull(glm::dvec2 lo, glm::dvec2 hi, const std::vector<glm::dvec2>& hull) {
  if (hull.size() < 3) return true;  // degenerate projection: the bounds decide
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 a = hull[i];
    const glm::dvec2 b = hull[(i + 1) % hull.size()];
    // The polygon lies left of a->b; the rectangle is separated when all four corners lie right.
    const bool allRight = cross(a, b, lo) < 0.0 && cross(a, b, {hi.x, lo.y}) < 0.0 && cross(a, b, hi) < 0.0 &&
                          cross(a, b, {lo.x, hi.y}) < 0.0;
    if (allRight) return false;
  }
  return true;
}

}  // namespace

TileSet visibleTiles(const RayGeometry& g, glm::ivec2 imageSize, glm::ivec2 tileSize, std::span<const IndexBox> boxes) {
  TileSet set;
  set.tileSize = tileSize;
  set.grid = tileGrid(imageSize, tileSize);
  std::vector<uint8_t> marked(set.total(), 0);
  // Tiles whose pixel centres, widened by one pixel, meet the projected box (the convex hull
  // of its corners, in pixel index coordinates: pixel i's centre at i). The margin: the GPU
  // traces float rays, which may graze a box edge the double projection misses.
  std::vector<glm::dvec2> corners;
  std::vector<glm::dvec2> hull;
  corners.reserve(8);
  hull.reserve(16);
  const auto markHull = [&](glm::dvec2 lo, glm::dvec2 hi) {
    const glm::dvec2 first = glm::max(glm::floor(lo) - 1.0, glm::dvec2(0.0));
    const glm::dvec2 last = glm::min(glm::ceil(hi) + 1.0, glm::dvec2(imageSize - 1));
    if (last.x < first.x || last.y < first.y) return;
    convexHull(corners, hull);
    const glm::ivec2 firstTile = glm::ivec2(first) / tileSize;
    const glm::ivec2 lastTile = glm::ivec2(last) / tileSize;
    for (int ty = firstTile.y; ty <= lastTile.y; ++ty) {
      for (int tx = firstTile.x; tx <= lastTile.x; ++tx) {
        const glm::dvec2 tileLo = glm::dvec2(glm::ivec2(tx, ty) * tileSize) - 1.0;
        const glm::dvec2 tileHi = glm::dvec2(glm::ivec2(tx + 1, ty + 1) * tileSize);  // last centre + 1
        if (rectangleMeetsHull(tileLo, tileHi, hull)) marked[std::size_t(ty) * set.grid.x + tx] = 1;
      }
    }
  };
  const glm::dvec2 pixels(imageSize);
  const glm::dvec2 pitch = 2.0 * g.frame.halfExtent / pixels;
  // Index-space offset from the ray origin -> (right, up, forward) coordinates.
  const glm::dmat3 toView = glm::inverse(glm::dmat3(g.right, g.up, g.forward));
  const bool perspective = g.frame.perspective;
  bool everything = !(pitch.x > 0.0 && pitch.y > 0.0);
  for (const IndexBox& box : boxes) {
    if (everything) break;
    glm::dvec2 lo(std::numeric_limits<double>::infinity());
    glm::dvec2 hi(-std::numeric_limits<double>::infinity());
    int behind = 0;
    int atEye = 0;
    corners.clear();
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                         (corner & 4) ? box.hi.z : box.lo.z);
      const glm::dvec3 c = toView * (p - g.origin);
      glm::dvec2 q(c.x, c.y);
      if (perspective) {
        // Rays leave the eye forward: a box wholly behind its plane is never seen; one
        // that reaches the plane projects without bound.
        if (c.z < 0.0) ++behind;
        if (!(c.z > 0.0)) {
          ++atEye;
          continue;
        }
        q /= c.z;
      }
      const glm::dvec2 pixel(q.x / pitch.x + 0.5 * pixels.x - 0.5, 0.5 * pixels.y - 0.5 - q.y / pitch.y);
      lo = glm::min(lo, pixel);
      hi = glm::max(hi, pixel);
      corners.push_back(pixel);
    }
    if (behind == 8) continue;
    if (atEye > 0 || !std::isfinite(lo.x) || !std::isfinite(lo.y) || !std::isfinite(hi.x) || !std::isfinite(hi.y)) {
      everything = true;
      break;
    }
    markHull(lo, hi);
  }
  if (everything) std::fill(marked.begin(), marked.end(), uint8_t(1));
  set.tiles.reserve(marked.size());
  for (int ty = 0; ty < set.grid.y; ++ty) {
    for (int tx = 0; tx < set.grid.x; ++tx) {
      if (marked[std::size_t(ty) * set.grid.x + tx]) set.tiles.push_back(packTile({tx, ty}));
    }
  }
  return set;
}

}  // namespace voltra::render
