// Bricking: the volume is cut into bricks of brickSize^3 voxels; each brick is stored in
// an atlas slot of (brickSize + 2 apron)^3 texels, the apron copied from the neighbours
// (clamped at the volume border), so filtering inside a slot matches filtering the whole
// volume. Or one slot holds the whole volume and its apron (wholeVolume): the page table
// still says which bricks rays may skip, and rays cross brick faces without leaving the
// slot (README, "Atlas layout"). Value ranges are kept per cell (a cube of cellSize voxels inside a brick) for
// empty-space skipping. This file knows no Vulkan: it describes layouts and fills bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra {

struct BrickLayout {
  glm::ivec3 volumeDims{0};
  int brickSize = 32;
  int apron = 1;
  glm::ivec3 grid{0};        // bricks per axis
  bool wholeVolume = false;  // one atlas slot holds every brick

  int slotSize() const { return brickSize + 2 * apron; }  // of one brick
  // The texels of the slot that holds a brick, and the voxel at its first texel.
  glm::ivec3 slotExtent() const { return wholeVolume ? volumeDims + 2 * apron : glm::ivec3(slotSize()); }
  glm::ivec3 slotFirstVoxel(glm::ivec3 brick) const {
    return wholeVolume ? glm::ivec3(-apron) : brick * brickSize - apron;
  }
  // Slots with every brick resident.
  std::size_t slotCount() const { return wholeVolume ? 1 : brickCount(); }
  std::size_t brickCount() const { return std::size_t(grid.x) * grid.y * grid.z; }
  std::size_t brickIndex(glm::ivec3 b) const {
    return std::size_t(b.x) + std::size_t(grid.x) * (std::size_t(b.y) + std::size_t(grid.y) * b.z);
  }
  glm::ivec3 brickCoord(std::size_t index) const {
    return {int(index % grid.x), int((index / grid.x) % grid.y), int(index / (std::size_t(grid.x) * grid.y))};
  }
};

// brickSize in [4, 256], apron in [1, 2] (2 for on-the-fly gradients).
BrickLayout makeBrickLayout(glm::ivec3 volumeDims, int brickSize, int apron, bool wholeVolume = false);

// Min and max storage value (see Volume::storageValue) over every voxel that a trilinear
// sample inside each cell reads: the cell and `margin` voxels around it (1 for trilinear;
// more when a sample's contribution also depends on samples a step away, as with
// pre-integration).
struct CellRanges {
  int cellSize = 8;
  int margin = 1;
  glm::ivec3 grid{0};
  std::vector<float> min;
  std::vector<float> max;
  std::size_t cellIndex(glm::ivec3 c) const {
    return std::size_t(c.x) + std::size_t(grid.x) * (std::size_t(c.y) + std::size_t(grid.y) * c.z);
  }
};

CellRanges computeCellRanges(const Volume& volume, int cellSize, int margin = 1);

// How bricks are arranged in the atlas image: slots in a 3D grid, filled x first. At most
// kMaxSlotsPerAxis per axis: the page table packs a slot's coordinates in 10 bits each.
constexpr int kMaxSlotsPerAxis = 1023;

struct AtlasLayout {
  glm::ivec3 slots{1};
  glm::ivec3 slotExtent{34};
  std::size_t capacity() const { return std::size_t(slots.x) * slots.y * slots.z; }
  glm::ivec3 extent() const { return slots * slotExtent; }
  glm::ivec3 slotCoord(std::size_t slot) const {
    return {int(slot % slots.x), int((slot / slots.x) % slots.y), int(slot / (std::size_t(slots.x) * slots.y))};
  }
};

// The smallest near-cubic arrangement of `slotCount` slots with no side above maxDimension.
AtlasLayout makeAtlasLayout(std::size_t slotCount, glm::ivec3 slotExtent, int maxDimension);

// What an atlas texel holds.
enum class AtlasEncoding {
  kValue8,              // R8 unorm: storage value of a uint8 volume (exact)
  kValue16,             // R16 unorm: storage value
  kValueFloat,          // R32 float: storage value
  kValueGradient16,     // RGBA16 unorm: value and central differences, 0 at 32767
  kValueGradientFloat,  // RGBA32 float: value and central differences
  kClassified16,        // RGBA16 unorm: premultiplied colour and step opacity (pre-classification)
  kCorners8,            // RGBA16 uint: the eight uint8 voxels of the cell whose lowest corner this texel is,
                        // byte i = voxel (x + (i & 1), y + (i >> 1 & 1), z + (i >> 2)): one load per
                        // trilinear sample (shaders/lib/brick_sampling.glsl, cornersTrilinear)
  kCorners16,           // RGBA32 uint: the same for uint16 and int16 volumes, 16-bit codes as kValue16's
};
constexpr bool isCornerAtlas(AtlasEncoding encoding) {
  return encoding == AtlasEncoding::kCorners8 || encoding == AtlasEncoding::kCorners16;
}
constexpr int cornerBits(AtlasEncoding encoding) {
  return encoding == AtlasEncoding::kCorners8 ? 8 : (encoding == AtlasEncoding::kCorners16 ? 16 : 0);
}
constexpr std::size_t texelBytes(AtlasEncoding encoding) {
  switch (encoding) {
    case AtlasEncoding::kValue8: return 1;
    case AtlasEncoding::kValue16: return 2;
    case AtlasEncoding::kValueFloat: return 4;
    case AtlasEncoding::kValueGradient16:
    case AtlasEncoding::kClassified16: return 8;
    case AtlasEncoding::kValueGradientFloat: return 16;
    case AtlasEncoding::kCorners8: return 8;
    case AtlasEncoding::kCorners16: return 16;
  }
  return 0;
}
AtlasEncoding valueEncoding(VoxelType type, bool withGradient);
// The corner atlas of a volume type: kCorners8 for uint8, kCorners16 for uint16 and int16
// (exact, like their value atlases); none for the others.
std::optional<AtlasEncoding> cornerEncoding(VoxelType type);

// Gradient decoding for the shader: g = encoded * scale + bias.
glm::dvec2 gradientDecode(AtlasEncoding encoding);

// Storage value -> windowed value clamp((s - lo) * scale, 0, 1). The subtraction comes
// first: for a window much narrower than the data, s - lo is exact in float (Sterbenz)
// where s * scale + bias would cancel catastrophically.
struct WindowMap {
  double scale = 1.0;
  double lo = 0.0;  // storage value of the window's low end
  double apply(double s) const {
    const double w = (s - lo) * scale;
    return w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);
  }
};
WindowMap makeWindowMap(const Volume& volume, double lo, double hi);

struct Preclassification {
  const TransferLut* lut = nullptr;
  WindowMap window;
};

// Texel layers [begin, end) of a slot along z.
struct SlotLayers {
  int begin = 0;
  int end = 0;
};

// Writes the slot that holds `brick` (slotExtent() texels, x fastest) into `out`.
void fillSlot(const Volume& volume, const BrickLayout& layout, glm::ivec3 brick, AtlasEncoding encoding,
              std::span<std::byte> out, const Preclassification& classification = {});
// Writes only the given z layers of the slot (a slotExtent() x-y layer each): large slots
// are filled in slabs, on several threads and through a small staging buffer.
void fillSlotLayers(const Volume& volume, const BrickLayout& layout, glm::ivec3 brick, AtlasEncoding encoding,
                    SlotLayers layers, std::span<std::byte> out, const Preclassification& classification = {});

}  // namespace voltra
