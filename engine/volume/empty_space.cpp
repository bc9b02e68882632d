#include "volume/empty_space.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra {
namespace {

bool cellContributes(const SkipCriteria& criteria, double storageMin, double storageMax) {
  const double lo = criteria.window.apply(storageMin);
  const double hi = criteria.window.apply(storageMax);
  switch (criteria.rule) {
    case SkipRule::kNever: return true;
    case SkipRule::kTransparent: return criteria.lut->maxOpacity(lo, hi) > 0.0;
    case SkipRule::kTransparentBelowMax: return criteria.lut->maxOpacity(0.0, hi) > 0.0;
    case SkipRule::kTransparentAboveMin: return criteria.lut->maxOpacity(lo, 1.0) > 0.0;
    case SkipRule::kZero: return hi > 0.0;
    case SkipRule::kIsoRange: return lo < criteria.iso && hi >= criteria.iso;
    case SkipRule::kPreintegrated: return criteria.preintegration->maxOpacity(lo, hi) > 0.0;
  }
  return true;
}

}  // namespace

uint32_t packHalfVoxels(glm::ivec3 h) {
  if (glm::any(glm::lessThan(h, glm::ivec3(0))) || glm::any(glm::greaterThan(h, glm::ivec3(1023)))) {
    fail("occupancy box out of range");
  }
  return uint32_t(h.x) | (uint32_t(h.y) << 10) | (uint32_t(h.z) << 20);
}

glm::dvec3 unpackHalfVoxels(uint32_t packed) {
  return 0.5 * glm::dvec3(packed & 1023u, (packed >> 10) & 1023u, (packed >> 20) & 1023u);
}

BrickPlan planBricks(const BrickLayout& layout, const CellRanges& cells, const SkipCriteria& criteria, bool skipping) {
  if (layout.brickSize % cells.cellSize != 0) fail("cell size ", cells.cellSize, " must divide brick size ", layout.brickSize);
  const bool needsLut = criteria.rule == SkipRule::kTransparent || criteria.rule == SkipRule::kTransparentBelowMax ||
                        criteria.rule == SkipRule::kTransparentAboveMin;
  if (skipping && needsLut && !criteria.lut) fail("planBricks: skip rule needs a transfer function table");
  if (skipping && criteria.rule == SkipRule::kPreintegrated && !criteria.preintegration) {
    fail("planBricks: skip rule needs a pre-integration table");
  }
  const std::size_t count = layout.brickCount();
  BrickPlan plan;
  plan.resident.assign(count, 0);
  plan.occupancyLo.assign(count, 0);
  plan.occupancyHi.assign(count, 0);
  plan.aboveIso.assign(count, 0);
  plan.valueMin.assign(count, 0.0f);
  plan.valueMax.assign(count, 0.0f);
  plan.rule = skipping ? criteria.rule : SkipRule::kNever;
  const int cellsPerBrick = layout.brickSize / cells.cellSize;
  const int fullBrick = 2 * layout.brickSize;

  for (std::size_t b = 0; b < count; ++b) {
    const glm::ivec3 brick = layout.brickCoord(b);
    glm::ivec3 lo(fullBrick), hi(0);
    double brickMin = 1e300, brickMax = -1e300;
    bool any = false;
    for (int z = 0; z < cellsPerBrick; ++z) {
      for (int y = 0; y < cellsPerBrick; ++y) {
        for (int x = 0; x < cellsPerBrick; ++x) {
          const glm::ivec3 cell = brick * cellsPerBrick + glm::ivec3(x, y, z);
          if (glm::any(glm::greaterThanEqual(cell, cells.grid))) continue;  // beyond the volume
          const std::size_t c = cells.cellIndex(cell);
          brickMin = std::min(brickMin, double(cells.min[c]));
          brickMax = std::max(brickMax, double(cells.max[c]));
          if (skipping && !cellContributes(criteria, cells.min[c], cells.max[c])) continue;
          any = true;
          lo = glm::min(lo, 2 * cells.cellSize * glm::ivec3(x, y, z));
          hi = glm::max(hi, 2 * cells.cellSize * glm::ivec3(x + 1, y + 1, z + 1));
        }
      }
    }
    // Rounded outwards to float, then one unorm16 step further (atlas quantisation).
    constexpr double kAtlasStep = 1.0 / 65535.0;
    plan.valueMin[b] = std::nextafter(float(brickMin - kAtlasStep), -INFINITY);
    plan.valueMax[b] = std::nextafter(float(brickMax + kAtlasStep), INFINITY);
    if (skipping && criteria.rule == SkipRule::kIsoRange) {
      // Cells may each miss the iso value while the brick straddles it (one cell above,
      // its neighbour below): the brick is only skipped when it lies on one side.
      any = cellContributes(criteria, brickMin, brickMax);
      lo = glm::ivec3(0);
      hi = glm::ivec3(fullBrick);
      plan.aboveIso[b] = criteria.window.apply(brickMin) >= criteria.iso ? 1 : 0;
    }
    if (!any) continue;
    const bool clipsRays = criteria.rule == SkipRule::kTransparent || criteria.rule == SkipRule::kPreintegrated;
    if (!clipsRays || !skipping) {
      lo = glm::ivec3(0);  // only composite clips rays to the occupied cells
      hi = glm::ivec3(fullBrick);
    }
    plan.resident[b] = 1;
    plan.occupancyLo[b] = packHalfVoxels(lo);
    plan.occupancyHi[b] = packHalfVoxels(glm::min(hi, glm::ivec3(fullBrick)));
    ++plan.residentCount;
  }
  return plan;
}

}  // namespace voltra
