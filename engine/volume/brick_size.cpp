#include "volume/brick_size.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra {
namespace {

// A brick crossing costs about as much as three samples: measured on lavapipe (accuracy
// anchor of ../shared/bench/workload.md, shaded, nearest, step 4, where skipping leaves
// nothing out so only crossings change): 32^3 -> 64^3 -> 128^3 bricks took 12.4, 10.2 and
// 9.7 ms, 2.3 to 3.2 samples' worth of time per crossing saved. Half of it is the batch of
// four fetches cut short at a brick face.
constexpr double kCrossingCost = 3.0;

// Larger bricks waste atlas memory on the empty parts of resident bricks (and on the
// padding of bricks that stick out of the volume): a candidate may take at most this many
// times the texels of 32^3 bricks, or kFreeTexels, whichever is more (8 Mi texels: 16 MiB
// as R16, 128 MiB as RGBA32F, small beside what any device offers).
constexpr double kMemoryFactor = 2.0;
constexpr double kFreeTexels = double(1 << 23);

constexpr int kSmallestCandidate = 32;
constexpr int kLargestCandidate = 256;

double meanProjectedArea(glm::dvec3 e) { return 0.5 * (e.x * e.y + e.y * e.z + e.z * e.x); }

BrickSizeEstimate estimate(glm::ivec3 volumeDims, int brickSize, int apron, const CellRanges& cells,
                           const SkipCriteria& criteria, bool skipping, double step) {
  const BrickLayout layout = makeBrickLayout(volumeDims, brickSize, apron);
  const BrickPlan plan = planBricks(layout, cells, criteria, skipping);
  BrickSizeEstimate e;
  e.brickSize = brickSize;
  const glm::dvec3 dims(volumeDims);
  const double slotTexels = std::pow(double(layout.slotSize()), 3.0);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    const glm::dvec3 origin = glm::dvec3(layout.brickCoord(b) * brickSize);
    const glm::dvec3 extent = glm::min(origin + double(brickSize), dims) - origin;
    e.crossingArea += meanProjectedArea(extent);
    if (!plan.resident[b]) continue;
    e.residentTexels += slotTexels;
    const auto unpack = [](uint32_t packed) {
      return 0.5 * glm::dvec3(packed & 1023u, (packed >> 10) & 1023u, (packed >> 20) & 1023u);
    };
    const glm::dvec3 lo = glm::min(origin + unpack(plan.occupancyLo[b]), dims);
    const glm::dvec3 hi = glm::min(origin + unpack(plan.occupancyHi[b]), dims);
    const glm::dvec3 size = glm::max(hi - lo, glm::dvec3(0.0));
    e.sampleVolume += size.x * size.y * size.z;
  }
  e.cost = e.sampleVolume / step + kCrossingCost * e.crossingArea;
  return e;
}

}  // namespace

BrickSizeChoice chooseBrickSize(glm::ivec3 volumeDims, int apron, const CellRanges& cells,
                                const SkipCriteria& criteria, bool skipping, double step) {
  if (!(step > 0.0)) fail("chooseBrickSize: step must be positive, got ", step);
  if (kSmallestCandidate % cells.cellSize != 0) {
    fail("chooseBrickSize: cell size ", cells.cellSize, " does not divide ", kSmallestCandidate);
  }
  const int longest = std::max({volumeDims.x, volumeDims.y, volumeDims.z});
  BrickSizeChoice choice;
  for (int size = kSmallestCandidate; size <= kLargestCandidate; size *= 2) {
    choice.candidates.push_back(estimate(volumeDims, size, apron, cells, criteria, skipping, step));
    if (size >= longest) break;  // one brick per axis already
  }
  const double memoryLimit = std::max(kMemoryFactor * choice.candidates.front().residentTexels, kFreeTexels);
  const BrickSizeEstimate* best = &choice.candidates.front();
  for (auto& candidate : choice.candidates) {
    candidate.withinMemory = candidate.residentTexels <= memoryLimit;
    if (candidate.withinMemory && candidate.cost < best->cost) best = &candidate;
  }
  choice.brickSize = best->brickSize;
  return choice;
}

}  // namespace voltra
