#include "volume/empty_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"

namespace voltra {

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

namespace {

// Whether any table entry in a range has non-zero opacity, in constant time: the count of
// such entries up to each index.
class OpacitySupport {
 public:
  OpacitySupport(const TransferLut& lut, WindowMap window) : lut_(lut), window_(window), prefix_(lut.size + 1, 0) {
    for (int i = 0; i < lut.size; ++i) prefix_[i + 1] = prefix_[i] + (lut.rgba[4 * i + 3] > 0.0f ? 1 : 0);
  }
  // Same decision as cellContributes with SkipRule::kTransparent, for storage values.
  bool contributes(double storageMin, double storageMax) const {
    const auto [first, last] = lut_.entriesSpanned(window_.apply(storageMin), window_.apply(storageMax));
    return prefix_[last + 1] > prefix_[first];
  }

 private:
  const TransferLut& lut_;
  WindowMap window_;
  std::vector<int> prefix_;
};

// Dual cells by their lower corner voxel i (per axis -1 ... dims - 1; corners outside the
// volume are clamped to its border voxels, as the sampler's clamp-to-edge does). `RawAt`
// reads a voxel's raw value: typed array access for dense volumes, the block table for
// sparse ones.
template <typename RawAt>
class DualCells {
 public:
  DualCells(const Volume& volume, const CellRanges& cells, const OpacitySupport& support, RawAt rawAt)
      : last_(volume.dims() - 1),
        offset_(volume.storageOffset()),
        inverseScale_(1.0 / volume.storageScale()),
        cells_(cells),
        support_(support),
        rawAt_(rawAt) {}

  bool contributes(glm::ivec3 i) const {
    // Both corners of dual cell i lie in the footprint of cell (i + 1) / size, whose range
    // holds theirs: a cell that cannot contribute answers for its dual cells.
    const glm::ivec3 cell = glm::clamp((i + 1) / cells_.cellSize, glm::ivec3(0), cells_.grid - 1);
    const std::size_t c = cells_.cellIndex(cell);
    if (!support_.contributes(cells_.min[c], cells_.max[c])) return false;
    const glm::ivec3 a = glm::clamp(i, glm::ivec3(0), last_), b = glm::clamp(i + 1, glm::ivec3(0), last_);
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (int corner = 0; corner < 8; ++corner) {
      const double raw = rawAt_({(corner & 1) ? b.x : a.x, (corner & 2) ? b.y : a.y, (corner & 4) ? b.z : a.z});
      lo = std::min(lo, raw);
      hi = std::max(hi, raw);
    }
    return support_.contributes((lo - offset_) * inverseScale_, (hi - offset_) * inverseScale_);
  }

  // The first slab along `axis`, from `from` towards `to` (inclusive, either direction),
  // whose dual cells within `lo`..`hi` on the other axes hold one that contributes.
  std::optional<int> firstContributingSlab(int axis, int from, int to, glm::ivec3 lo, glm::ivec3 hi) const {
    const int direction = to >= from ? 1 : -1;
    for (int slab = from;; slab += direction) {
      glm::ivec3 a = lo, b = hi;
      a[axis] = b[axis] = slab;
      for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
          for (int x = a.x; x <= b.x; ++x)
            if (contributes({x, y, z})) return slab;
      if (slab == to) return std::nullopt;
    }
  }

 private:
  glm::ivec3 last_;
  double offset_;
  double inverseScale_;
  const CellRanges& cells_;
  const OpacitySupport& support_;
  RawAt rawAt_;
};

// The part of `cellBox` (half voxels from the brick origin at `origin`) that the dual
// cells contributing inside it span, or `cellBox` itself if none does (the cells' ranges
// are wider than their dual cells').
template <typename RawAt>
HalfVoxelBox tightenBox(const DualCells<RawAt>& dual, const Volume& volume, glm::ivec3 origin, HalfVoxelBox cellBox) {
  // Dual cell i spans half voxels [2 i + 1, 2 i + 3): those that meet the cell box.
  glm::ivec3 lo = origin + glm::ivec3(glm::floor(glm::dvec3(cellBox.lo - 1) / 2.0));
  glm::ivec3 hi = glm::min(origin + (cellBox.hi - 2) / 2, volume.dims() - 1);
  if (glm::any(glm::lessThan(hi, lo))) return cellBox;
  for (int axis = 0; axis < 3; ++axis) {
    const std::optional<int> first = dual.firstContributingSlab(axis, lo[axis], hi[axis], lo, hi);
    if (!first) return cellBox;
    lo[axis] = *first;
    hi[axis] = *dual.firstContributingSlab(axis, hi[axis], lo[axis], lo, hi);
  }
  // Clipped to the cell box (the brick, at most) and to the volume.
  return {glm::max(2 * (lo - origin) + 1, cellBox.lo),
          glm::min(glm::min(2 * (hi - origin) + 3, cellBox.hi), 2 * (volume.dims() - origin))};
}

template <typename RawAt>
void tightenBoxes(const DualCells<RawAt>& dual, const Volume& volume, const BrickLayout& layout, BrickPlan& plan) {
  const std::ptrdiff_t count = std::ptrdiff_t(layout.brickCount());
#pragma omp parallel for schedule(dynamic)
  for (std::ptrdiff_t b = 0; b < count; ++b) {
    if (!plan.resident[b]) continue;
    const glm::ivec3 origin = layout.brickCoord(std::size_t(b)) * layout.brickSize;
    OccupancyParts& parts = plan.occupancyParts[b];
    const bool split = parts[0] != parts[1];
    parts[0] = tightenBox(dual, volume, origin, parts[0]);
    parts[1] = split ? tightenBox(dual, volume, origin, parts[1]) : parts[0];
  }
}

// Bounding box of cells, in cells, [lo, hi).
struct CellBox {
  glm::ivec3 lo{std::numeric_limits<int>::max()};
  glm::ivec3 hi{std::numeric_limits<int>::min()};
  bool empty() const { return hi.x <= lo.x; }
  void add(glm::ivec3 cell) {
    lo = glm::min(lo, cell);
    hi = glm::max(hi, cell + 1);
  }
  void add(const CellBox& other) {
    if (other.empty()) return;
    lo = glm::min(lo, other.lo);
    hi = glm::max(hi, other.hi);
  }
  long long volume() const {
    if (empty()) return 0;
    const glm::ivec3 e = hi - lo;
    return (long long)e.x * e.y * e.z;
  }
};

// The contributing cells of a brick (`contributes`, n^3 of them, x fastest) as the
// bounding boxes of the two sides of the cell plane that leaves the least volume in them,
// or their bounding box twice where no plane leaves less. Each axis in one pass: the box
// of each slab, then the boxes of all slabs before and after each plane.
std::array<CellBox, 2> splitContributingCells(const std::vector<uint8_t>& contributes, int n) {
  std::array<std::vector<CellBox>, 3> slabs;
  for (auto& axisSlabs : slabs) axisSlabs.assign(std::size_t(n), CellBox{});
  CellBox whole;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (!contributes[std::size_t(x) + std::size_t(n) * (std::size_t(y) + std::size_t(n) * z)]) continue;
        const glm::ivec3 cell(x, y, z);
        whole.add(cell);
        for (int axis = 0; axis < 3; ++axis) slabs[axis][std::size_t(cell[axis])].add(cell);
      }
  std::array<CellBox, 2> best{whole, whole};
  long long bestVolume = whole.volume();
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<CellBox> after(std::size_t(n) + 1);  // after[s]: slabs s ... n - 1
    for (int s = n - 1; s >= 0; --s) {
      after[s] = after[s + 1];
      after[s].add(slabs[axis][s]);
    }
    CellBox before;  // slabs 0 ... s - 1
    for (int s = 1; s < n; ++s) {
      before.add(slabs[axis][s - 1]);
      const long long volume = before.volume() + after[s].volume();
      if (volume < bestVolume) {
        bestVolume = volume;
        best = {before, after[s]};
      }
    }
  }
  return best;
}

}  // namespace

HalfVoxelBox boundingBox(const OccupancyParts& parts) {
  return {glm::min(parts[0].lo, parts[1].lo), glm::max(parts[0].hi, parts[1].hi)};
}

uint32_t packHalfVoxels(glm::ivec3 h) {
  if (glm::any(glm::lessThan(h, glm::ivec3(0))) || glm::any(glm::greaterThan(h, glm::ivec3(1023)))) {
    fail("occupancy box out of range");
  }
  return uint32_t(h.x) | (uint32_t(h.y) << 10) | (uint32_t(h.z) << 20);
}

glm::dvec3 unpackHalfVoxels(uint32_t packed) {
  return 0.5 * glm::dvec3(packed & 1023u, (packed >> 10) & 1023u, (packed >> 20) & 1023u);
}

bool pageTableHoldsParts(int brickSize) { return brickSize <= kMaxBrickSizeForOccupancyParts; }

std::array<uint32_t, 3> packOccupancyParts(const OccupancyParts& parts) {
  std::array<uint32_t, 3> words{};
  int k = 0;
  for (const HalfVoxelBox& part : parts) {
    for (const glm::ivec3& corner : {part.lo, part.hi}) {
      for (int axis = 0; axis < 3; ++axis, ++k) {
        if (corner[axis] < 0 || corner[axis] > 255) fail("occupancy part out of range: ", corner[axis], " half voxels");
        words[k / 4] |= uint32_t(corner[axis]) << (8 * (k % 4));
      }
    }
  }
  return words;
}

std::array<VoxelBox, 2> unpackOccupancyParts(const std::array<uint32_t, 3>& words) {
  auto byte = [&](int k) { return double((words[k / 4] >> (8 * (k % 4))) & 255u); };
  std::array<VoxelBox, 2> parts;
  for (int i = 0; i < 2; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      parts[i].lo[axis] = 0.5 * byte(6 * i + axis);
      parts[i].hi[axis] = 0.5 * byte(6 * i + 3 + axis);
    }
  }
  return parts;
}

BrickPlan planBricks(const BrickLayout& layout, const CellRanges& cells, const SkipCriteria& criteria, bool skipping) {
  if (layout.brickSize % cells.cellSize != 0)
    fail("cell size ", cells.cellSize, " must divide brick size ", layout.brickSize);
  const bool needsLut = criteria.rule == SkipRule::kTransparent || criteria.rule == SkipRule::kTransparentBelowMax ||
                        criteria.rule == SkipRule::kTransparentAboveMin;
  if (skipping && needsLut && !criteria.lut) fail("planBricks: skip rule needs a transfer function table");
  if (skipping && criteria.rule == SkipRule::kPreintegrated && !criteria.preintegration) {
    fail("planBricks: skip rule needs a pre-integration table");
  }
  const std::size_t count = layout.brickCount();
  BrickPlan plan;
  plan.resident.assign(count, 0);
  plan.occupancyParts.assign(count, OccupancyParts{});
  plan.aboveIso.assign(count, 0);
  plan.valueMin.assign(count, 0.0f);
  plan.valueMax.assign(count, 0.0f);
  plan.rule = skipping ? criteria.rule : SkipRule::kNever;
  const int cellsPerBrick = layout.brickSize / cells.cellSize;
  const int fullBrick = 2 * layout.brickSize;
  std::vector<uint8_t> contributes(std::size_t(cellsPerBrick) * cellsPerBrick * cellsPerBrick);

  for (std::size_t b = 0; b < count; ++b) {
    const glm::ivec3 brick = layout.brickCoord(b);
    double brickMin = 1e300, brickMax = -1e300;
    bool any = false;
    std::fill(contributes.begin(), contributes.end(), uint8_t(0));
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
          contributes[std::size_t(x) + std::size_t(cellsPerBrick) * (std::size_t(y) + std::size_t(cellsPerBrick) * z)] =
              1;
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
      plan.aboveIso[b] = criteria.window.apply(brickMin) >= criteria.iso ? 1 : 0;
    }
    if (!any) continue;
    const bool clipsRays = criteria.rule == SkipRule::kTransparent || criteria.rule == SkipRule::kPreintegrated;
    OccupancyParts& parts = plan.occupancyParts[b];
    if (clipsRays && skipping) {
      const std::array<CellBox, 2> split = splitContributingCells(contributes, cellsPerBrick);
      for (int i = 0; i < 2; ++i) {
        parts[i] = {2 * cells.cellSize * split[i].lo,
                    glm::min(2 * cells.cellSize * split[i].hi, glm::ivec3(fullBrick))};
      }
    } else {
      parts.fill({glm::ivec3(0), glm::ivec3(fullBrick)});  // only composite clips rays to the occupied cells
    }
    plan.resident[b] = 1;
    ++plan.residentCount;
  }
  return plan;
}

void tightenOccupancyBoxes(const Volume& volume, const BrickLayout& layout, const CellRanges& cells,
                           const SkipCriteria& criteria, BrickPlan& plan) {
  if (plan.rule != SkipRule::kTransparent) return;
  if (!criteria.lut) fail("tightenOccupancyBoxes: skip rule needs a transfer function table");
  if (plan.resident.size() != layout.brickCount()) {
    fail("brick plan of ", plan.resident.size(), " bricks for a layout of ", layout.brickCount());
  }
  const OpacitySupport support(*criteria.lut, criteria.window);
  if (volume.isSparse()) {
    auto rawAt = [&](glm::ivec3 v) { return volume.rawValueAt(v); };
    tightenBoxes(DualCells(volume, cells, support, rawAt), volume, layout, plan);
    return;
  }
  volume.visit([&]<typename T>(std::span<const T> voxels) {
    auto rawAt = [&](glm::ivec3 v) { return double(voxels[volume.index(v.x, v.y, v.z)]); };
    tightenBoxes(DualCells(volume, cells, support, rawAt), volume, layout, plan);
  });
}

}  // namespace voltra
