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
// Crossing a brick that is not resident costs the lookup and the walk's arithmetic but no
// batch cut short: half as much. Counting such crossings at the full cost picked 64^3 bricks
// for brainmask.mgz (70% of its 32^3 bricks empty), which then took 2.54 M samples instead
// of 1.88 M and 25-27 ms instead of 20-21 ms: rays that terminate early spend their samples
// in front of the surface, where larger boxes add the most.
constexpr double kEmptyCrossingCost = 1.5;

// Larger bricks waste atlas memory on the empty parts of resident bricks (and on the
// padding of bricks that stick out of the volume): a candidate may take at most this many
// times the texels of 32^3 bricks, or kFreeTexels, whichever is more (8 Mi texels: 16 MiB
// as R16, 128 MiB as RGBA32F, small beside what any device offers).
constexpr double kMemoryFactor = 2.0;
constexpr double kFreeTexels = double(1 << 23);

constexpr int kSmallestCandidate = 32;
constexpr int kLargestCandidate = 256;

double meanProjectedArea(glm::dvec3 e) { return 0.5 * (e.x * e.y + e.y * e.z + e.z * e.x); }

// Per brick: the occupancy box in voxels (clipped to the volume), or none when the brick
// is not resident.
struct BrickBoxes {
  BrickLayout layout;
  std::vector<uint8_t> resident;
  std::vector<glm::dvec3> lo;
  std::vector<glm::dvec3> hi;
};

BrickBoxes boxesOfPlan(const BrickLayout& layout, const BrickPlan& plan) {
  BrickBoxes boxes{layout, plan.resident, std::vector<glm::dvec3>(layout.brickCount()),
                   std::vector<glm::dvec3>(layout.brickCount())};
  const glm::dvec3 dims(layout.volumeDims);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    const glm::dvec3 origin = glm::dvec3(layout.brickCoord(b) * layout.brickSize);
    const HalfVoxelBox box = boundingBox(plan.occupancyParts[b]);
    boxes.lo[b] = glm::min(origin + 0.5 * glm::dvec3(box.lo), dims);
    boxes.hi[b] = glm::min(origin + 0.5 * glm::dvec3(box.hi), dims);
  }
  return boxes;
}

// The boxes of bricks twice as large: a brick's occupied cells are those of its eight
// children, so its box is the bounding box of theirs (what planBricks would find, without
// another pass over the cells).
BrickBoxes mergeChildren(const BrickBoxes& children, int apron) {
  const BrickLayout layout = makeBrickLayout(children.layout.volumeDims, 2 * children.layout.brickSize, apron);
  BrickBoxes parents{layout, std::vector<uint8_t>(layout.brickCount(), 0),
                     std::vector<glm::dvec3>(layout.brickCount(), glm::dvec3(1e300)),
                     std::vector<glm::dvec3>(layout.brickCount(), glm::dvec3(-1e300))};
  for (std::size_t b = 0; b < children.layout.brickCount(); ++b) {
    if (!children.resident[b]) continue;
    const std::size_t parent = layout.brickIndex(children.layout.brickCoord(b) / 2);
    parents.resident[parent] = 1;
    parents.lo[parent] = glm::min(parents.lo[parent], children.lo[b]);
    parents.hi[parent] = glm::max(parents.hi[parent], children.hi[b]);
  }
  return parents;
}

BrickSizeEstimate estimate(const BrickBoxes& boxes, double step) {
  const BrickLayout& layout = boxes.layout;
  BrickSizeEstimate e;
  e.brickSize = layout.brickSize;
  const glm::dvec3 dims(layout.volumeDims);
  const double slotTexels = std::pow(double(layout.slotSize()), 3.0);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    const glm::dvec3 origin = glm::dvec3(layout.brickCoord(b) * layout.brickSize);
    const double area = meanProjectedArea(glm::min(origin + double(layout.brickSize), dims) - origin);
    e.crossingArea += area;
    if (!boxes.resident[b]) {
      e.emptyCrossingArea += area;
      continue;
    }
    e.residentTexels += slotTexels;
    const glm::dvec3 size = glm::max(boxes.hi[b] - boxes.lo[b], glm::dvec3(0.0));
    e.sampleVolume += size.x * size.y * size.z;
  }
  e.cost = e.sampleVolume / step + kCrossingCost * (e.crossingArea - e.emptyCrossingArea) +
           kEmptyCrossingCost * e.emptyCrossingArea;
  return e;
}

}  // namespace

BrickSizeChoice chooseBrickSize(glm::ivec3 volumeDims, int apron, const CellRanges& cells, const SkipCriteria& criteria,
                                bool skipping, double step) {
  if (!(step > 0.0)) fail("chooseBrickSize: step must be positive, got ", step);
  if (kSmallestCandidate % cells.cellSize != 0) {
    fail("chooseBrickSize: cell size ", cells.cellSize, " does not divide ", kSmallestCandidate);
  }
  const int longest = std::max({volumeDims.x, volumeDims.y, volumeDims.z});
  BrickSizeChoice choice;
  const BrickLayout smallest = makeBrickLayout(volumeDims, kSmallestCandidate, apron);
  choice.smallestPlan = planBricks(smallest, cells, criteria, skipping);
  BrickBoxes boxes = boxesOfPlan(smallest, choice.smallestPlan);
  for (int size = kSmallestCandidate;; size *= 2) {
    choice.candidates.push_back(estimate(boxes, step));
    if (size >= longest || size >= kLargestCandidate) break;  // one brick per axis already
    boxes = mergeChildren(boxes, apron);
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
