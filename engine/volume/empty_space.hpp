// Empty-space skipping decisions, made on the CPU whenever the transfer function,
// window, mode or iso value changes (never per frame): which bricks a ray may skip (and
// so need not be on the device at all), and, inside the others, the box of cells where
// samples can contribute. Each blend mode has its own notion of "contributes nothing".
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "volume/bricking.hpp"
#include "volume/preintegration.hpp"
#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra {

enum class SkipRule {
  kNever,                // average: every sample counts
  kTransparent,          // composite: step opacity is zero over the cell's value range
  kTransparentBelowMax,  // MIP: the opacity is zero from 0 up to the cell's max
  kTransparentAboveMin,  // MinIP: the opacity is zero from the cell's min up to 1
  kZero,                 // additive: the windowed values are all 0
  kIsoRange,             // isosurface: the iso value is outside the cell's range
  kPreintegrated,        // composite, pre-integrated: every slab between two values of the
                         // cell's range (widened by a step) is transparent
};

struct SkipCriteria {
  SkipRule rule = SkipRule::kTransparent;
  const TransferLut* lut = nullptr;
  const PreintegrationTable* preintegration = nullptr;
  WindowMap window;
  double iso = 0.5;
};

// A box in half voxels from a brick's origin, [lo, hi) per axis.
struct HalfVoxelBox {
  glm::ivec3 lo{0};
  glm::ivec3 hi{0};
  bool operator==(const HalfVoxelBox&) const = default;
};

// Where in a resident brick samples can contribute, as two boxes: the occupied cells on
// either side of the cell plane that leaves the least volume in their two bounding boxes,
// or the one bounding box twice where no plane does better. A ray takes the samples from
// its first entry into either box to its last exit (one run per brick, as with one box):
// on the bench workload rays take 9.5% fewer samples than with the one box, at the cost of
// a second ray-box test per brick crossing.
using OccupancyParts = std::array<HalfVoxelBox, 2>;

struct BrickPlan {
  SkipRule rule = SkipRule::kNever;            // what `skipping` was planned for (kNever when off)
  std::vector<uint8_t> resident;               // per brick: must be in the atlas
  std::vector<OccupancyParts> occupancyParts;  // per brick (whole brick when not clipped)
  std::vector<uint8_t> aboveIso;               // per skipped brick (isosurface): values above iso
  // Per brick, apron included: bounds of its stored values (storage units, as the atlas
  // holds them), widened by a unorm16 step so that quantised atlas texels stay inside.
  // MIP and MinIP rays skip a brick that cannot beat their current extreme.
  std::vector<float> valueMin;
  std::vector<float> valueMax;
  std::size_t residentCount = 0;
};

// Whether samples whose values span [storageMin, storageMax] (storage units) can
// contribute under `criteria`: what a cell of CellRanges is tested with.
bool cellContributes(const SkipCriteria& criteria, double storageMin, double storageMax);

// The box around both parts.
HalfVoxelBox boundingBox(const OccupancyParts& parts);

// A corner of a box in the page table's 10 bits per axis (x low), the form of large bricks'
// entries, and back in voxels (half-voxel units halved).
uint32_t packHalfVoxels(glm::ivec3 halfVoxels);
glm::dvec3 unpackHalfVoxels(uint32_t packed);

// The page table holds both parts, a byte per coordinate in half voxels, for bricks up to
// this size; larger bricks hold their bounding box (10 bits per coordinate), which at one
// brick per volume is what skipping has anyway.
constexpr int kMaxBrickSizeForOccupancyParts = 64;
bool pageTableHoldsParts(int brickSize);

// The page table's form of a brick's occupancy parts (shaders/shared/raycast_params.h):
// twelve bytes, lo and hi of the first part then of the second.
std::array<uint32_t, 3> packOccupancyParts(const OccupancyParts& parts);

// What the raycaster reads back from those words (occupancySpan in
// shaders/lib/brick_sampling.glsl): the two parts in voxels from the brick origin.
struct VoxelBox {
  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
};
std::array<VoxelBox, 2> unpackOccupancyParts(const std::array<uint32_t, 3>& words);

// With `skipping` off every brick is resident and its box is the whole brick.
BrickPlan planBricks(const BrickLayout& layout, const CellRanges& cells, const SkipCriteria& criteria, bool skipping);

// Composite (kTransparent) plans: shrinks each resident brick's box from whole cells to
// the dual cells that can contribute. A dual cell is the unit cube between eight voxel
// centres, [i + 1/2, i + 3/2) per axis; every trilinear sample in it lies between its
// eight corners' values (so does every nearest sample: the voxel cell [i, i + 1) lies in
// the two dual cells that have voxel i as a corner). The box stays in half voxels, the
// dual cells' grid. Each face moves inwards slab by slab until a slab holds a dual cell
// whose corners' range has non-zero opacity, so a brick full of contributing voxels costs
// six tests. Each occupancy part is shrunk on its side of the split. Other rules, and
// plans made with skipping off, are left as they are.
void tightenOccupancyBoxes(const Volume& volume, const BrickLayout& layout, const CellRanges& cells,
                           const SkipCriteria& criteria, BrickPlan& plan);

}  // namespace voltra
