#include "volume/contributing_bounds.hpp"

#include "core/error.hpp"

namespace voltra {

std::optional<IndexBounds> occupiedBounds(const BrickLayout& layout, const BrickPlan& plan) {
  if (plan.resident.size() != layout.brickCount()) fail("occupiedBounds: the plan is not of this layout");
  std::optional<IndexBounds> bounds;
  const glm::dvec3 dims(layout.volumeDims);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    if (!plan.resident[b]) continue;
    const glm::dvec3 origin(layout.brickCoord(b) * layout.brickSize);
    const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]);
    // Dual cells reach half a voxel past the outer voxels' centres, outside the volume.
    const glm::dvec3 lo = glm::clamp(origin + 0.5 * glm::dvec3(box.lo), glm::dvec3(0.0), dims);
    const glm::dvec3 hi = glm::clamp(origin + 0.5 * glm::dvec3(box.hi), glm::dvec3(0.0), dims);
    if (glm::any(glm::greaterThanEqual(lo, hi))) continue;
    bounds = bounds ? IndexBounds{glm::min(bounds->lo, lo), glm::max(bounds->hi, hi)} : IndexBounds{lo, hi};
  }
  return bounds;
}

std::optional<ContributingRegion> contributingRegion(const Volume& volume, const SkipCriteria& criteria) {
  const glm::dvec3 dims(volume.dims());
  if (criteria.rule == SkipRule::kNever) return ContributingRegion{{glm::dvec3(0.0), dims}, {}};
  constexpr int kBrickSize = 32, kCellSize = 8;  // the renderer's default bricks and cells
  const BrickLayout layout = makeBrickLayout(volume.dims(), kBrickSize, 1);
  const CellRanges cells = computeCellRanges(volume, kCellSize, 1);
  BrickPlan plan = planBricks(layout, cells, criteria, true);
  tightenOccupancyBoxes(volume, layout, cells, criteria, plan);
  const std::optional<IndexBounds> bounds = occupiedBounds(layout, plan);
  if (!bounds) return std::nullopt;
  ContributingRegion region{*bounds, {}};
  for (int z = 0; z < cells.grid.z; ++z)
    for (int y = 0; y < cells.grid.y; ++y)
      for (int x = 0; x < cells.grid.x; ++x) {
        const std::size_t c = cells.cellIndex({x, y, z});
        if (!cellContributes(criteria, cells.min[c], cells.max[c])) continue;
        if (region.cells.size() == kMaxRegionCells) {
          region.cells.clear();
          return region;
        }
        const glm::dvec3 lo = glm::max(glm::dvec3(x, y, z) * double(kCellSize), bounds->lo);
        const glm::dvec3 hi = glm::min(glm::dvec3(x + 1, y + 1, z + 1) * double(kCellSize), bounds->hi);
        if (glm::all(glm::lessThan(lo, hi))) region.cells.push_back({lo, hi});
      }
  return region;
}

}  // namespace voltra
