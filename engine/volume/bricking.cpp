#include "volume/bricking.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/error.hpp"

namespace voltra {
namespace {

int ceilDiv(int a, int b) { return (a + b - 1) / b; }

uint16_t unorm16(double v) { return static_cast<uint16_t>(std::floor(std::clamp(v, 0.0, 1.0) * 65535.0 + 0.5)); }

// Signed gradient in [-0.5, 0.5] -> unorm16 with 0 at code 32767.
uint16_t encodeGradient16(double g) {
  return static_cast<uint16_t>(std::clamp(std::floor(32767.5 + g * 65534.0), 0.0, 65535.0));
}

}  // namespace

BrickLayout makeBrickLayout(glm::ivec3 volumeDims, int brickSize, int apron, bool wholeVolume) {
  if (brickSize < 4 || brickSize > 256) fail("brick_size must be in [4, 256], got ", brickSize);
  if (apron < 1 || apron > 2) fail("brick apron must be 1 or 2, got ", apron);
  BrickLayout layout;
  layout.volumeDims = volumeDims;
  layout.brickSize = brickSize;
  layout.apron = apron;
  layout.grid = {ceilDiv(volumeDims.x, brickSize), ceilDiv(volumeDims.y, brickSize), ceilDiv(volumeDims.z, brickSize)};
  layout.wholeVolume = wholeVolume;
  return layout;
}

CellRanges computeCellRanges(const Volume& volume, int cellSize, int margin) {
  if (margin < 1) fail("cell range margin must be at least 1 voxel, got ", margin);
  CellRanges ranges;
  ranges.cellSize = cellSize;
  ranges.margin = margin;
  const glm::ivec3 dims = volume.dims();
  ranges.grid = {ceilDiv(dims.x, cellSize), ceilDiv(dims.y, cellSize), ceilDiv(dims.z, cellSize)};
  const std::size_t cells = std::size_t(ranges.grid.x) * ranges.grid.y * ranges.grid.z;
  ranges.min.assign(cells, std::numeric_limits<float>::max());
  ranges.max.assign(cells, std::numeric_limits<float>::lowest());

  const double offset = volume.storageOffset();
  const double inverseScale = 1.0 / volume.storageScale();
  if (volume.isSparse()) {
    // Whole constant blocks answer at once; cells are independent.
#pragma omp parallel for schedule(dynamic)
    for (int cz = 0; cz < ranges.grid.z; ++cz) {
      for (int cy = 0; cy < ranges.grid.y; ++cy) {
        for (int cx = 0; cx < ranges.grid.x; ++cx) {
          const glm::ivec3 c(cx, cy, cz);
          const glm::ivec3 lo = glm::max(c * cellSize - margin, glm::ivec3(0));
          const glm::ivec3 hi = glm::min((c + 1) * cellSize - 1 + margin, dims - 1);
          const ValueRange r = volume.rawRangeOfBox(lo, hi);
          const std::size_t i = ranges.cellIndex(c);
          ranges.min[i] = static_cast<float>((r.min - offset) * inverseScale);
          ranges.max[i] = static_cast<float>((r.max - offset) * inverseScale);
        }
      }
    }
    return ranges;
  }
  volume.visit([&]<typename T>(std::span<const T> voxels) {
  // Each cell scans its widened footprint [c*C - margin, (c+1)*C - 1 + margin]; cells are
  // independent.
#pragma omp parallel for schedule(dynamic)
    for (int cz = 0; cz < ranges.grid.z; ++cz) {
      const int z0 = std::max(cz * cellSize - margin, 0), z1 = std::min((cz + 1) * cellSize - 1 + margin, dims.z - 1);
      for (int cy = 0; cy < ranges.grid.y; ++cy) {
        const int y0 = std::max(cy * cellSize - margin, 0), y1 = std::min((cy + 1) * cellSize - 1 + margin, dims.y - 1);
        for (int cx = 0; cx < ranges.grid.x; ++cx) {
          const int x0 = std::max(cx * cellSize - margin, 0),
                    x1 = std::min((cx + 1) * cellSize - 1 + margin, dims.x - 1);
          double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
          for (int z = z0; z <= z1; ++z) {
            for (int y = y0; y <= y1; ++y) {
              const std::size_t row = volume.index(0, y, z);
              for (int x = x0; x <= x1; ++x) {
                const double s = double(voxels[row + x]);
                lo = std::min(lo, s);
                hi = std::max(hi, s);
              }
            }
          }
          const std::size_t c = ranges.cellIndex({cx, cy, cz});
          ranges.min[c] = static_cast<float>((lo - offset) * inverseScale);
          ranges.max[c] = static_cast<float>((hi - offset) * inverseScale);
        }
      }
    }
  });
  return ranges;
}

AtlasLayout makeAtlasLayout(std::size_t slotCount, glm::ivec3 slotExtent, int maxDimension) {
  const glm::ivec3 perAxis = glm::min(glm::ivec3(maxDimension) / slotExtent, glm::ivec3(kMaxSlotsPerAxis));
  if (perAxis.x < 1 || perAxis.y < 1 || perAxis.z < 1) {
    fail("an atlas slot of ", slotExtent.x, "x", slotExtent.y, "x", slotExtent.z,
         " texels exceeds maxImageDimension3D=", maxDimension);
  }
  slotCount = std::max<std::size_t>(slotCount, 1);
  AtlasLayout layout;
  layout.slotExtent = slotExtent;
  layout.slots.x = std::min(perAxis.x, int(std::ceil(std::cbrt(double(slotCount)))));
  layout.slots.y = std::min(perAxis.y, int(std::ceil(std::sqrt(double(slotCount) / layout.slots.x))));
  const std::size_t perLayer = std::size_t(layout.slots.x) * layout.slots.y;
  const std::size_t layers = (slotCount + perLayer - 1) / perLayer;
  if (layers > std::size_t(perAxis.z)) {
    fail(slotCount, " slots of ", slotExtent.x, "x", slotExtent.y, "x", slotExtent.z,
         " texels do not fit one atlas within maxImageDimension3D=", maxDimension);
  }
  layout.slots.z = int(layers);
  return layout;
}

AtlasEncoding valueEncoding(VoxelType type, bool withGradient) {
  if (type == VoxelType::kFloat32)
    return withGradient ? AtlasEncoding::kValueGradientFloat : AtlasEncoding::kValueFloat;
  // Half the memory of R16 for the same filtered values: the volume sampler addresses with
  // clamp-to-border (see Renderer), which keeps lavapipe on its float filtering path.
  if (type == VoxelType::kUint8 && !withGradient) return AtlasEncoding::kValue8;
  return withGradient ? AtlasEncoding::kValueGradient16 : AtlasEncoding::kValue16;
}

std::optional<AtlasEncoding> cornerEncoding(VoxelType type) {
  if (type == VoxelType::kUint8) return AtlasEncoding::kCorners8;
  if (type == VoxelType::kUint16 || type == VoxelType::kInt16) return AtlasEncoding::kCorners16;
  return std::nullopt;
}

glm::dvec2 gradientDecode(AtlasEncoding encoding) {
  if (encoding == AtlasEncoding::kValueGradient16) return {65535.0 / 65534.0, -32767.0 / 65534.0};
  return {1.0, 0.0};
}

WindowMap makeWindowMap(const Volume& volume, double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) fail("window [", lo, ", ", hi, "] must have lo < hi");
  // windowed = (raw - lo) / (hi - lo), raw = offset + s * scale
  const double width = hi - lo;
  return {.scale = volume.storageScale() / width, .lo = (lo - volume.storageOffset()) / volume.storageScale()};
}

namespace {

// One slot of one encoding from typed voxels. Clamped index tables per axis turn the
// apron's clamp-to-edge into plain lookups, so the inner loop has no branches.
// The voxels a slot reads: all of a dense volume, or a box of a sparse one read into a
// dense buffer (boxLo: the box's first voxel, boxDims: its extent).
template <typename T>
struct VoxelWindow {
  std::span<const T> voxels;
  glm::ivec3 boxLo{0};
  glm::ivec3 boxDims{0};
};

template <AtlasEncoding kEncoding, typename T>
void fillSlotTyped(const VoxelWindow<T>& window, glm::ivec3 dims, glm::ivec3 first, glm::ivec3 slot, SlotLayers layers,
                   double offset, double inverseScale, std::byte* out, const Preclassification& classification) {
  // next: the voxel one texel on, clamped like the texel itself (a corner atlas's cells).
  std::vector<std::size_t> index[3], below[3], above[3], next[3];
  const std::span<const T> voxels = window.voxels;
  const std::size_t stride[3] = {1, std::size_t(window.boxDims.x), std::size_t(window.boxDims.x) * window.boxDims.y};
  for (int axis = 0; axis < 3; ++axis) {
    const int lo = window.boxLo[axis];
    for (int t = 0; t < slot[axis]; ++t) {
      const int i = std::clamp(first[axis] + t, 0, dims[axis] - 1);
      index[axis].push_back(std::size_t(i - lo) * stride[axis]);
      below[axis].push_back(std::size_t(std::max(i - 1, 0) - lo) * stride[axis]);
      above[axis].push_back(std::size_t(std::min(i + 1, dims[axis] - 1) - lo) * stride[axis]);
      next[axis].push_back(std::size_t(std::clamp(first[axis] + t + 1, 0, dims[axis] - 1) - lo) * stride[axis]);
    }
  }
  auto storage = [&](std::size_t i) { return (double(voxels[i]) - offset) * inverseScale; };
  auto code16 = [&](std::size_t i) -> uint16_t {
    if constexpr (std::is_same_v<T, uint8_t>)
      return static_cast<uint16_t>(voxels[i] * 257u);
    else if constexpr (std::is_same_v<T, uint16_t>)
      return voxels[i];
    else if constexpr (std::is_same_v<T, int16_t>)
      return static_cast<uint16_t>(int(voxels[i]) + 32768);
    else
      return unorm16(storage(i));
  };
  constexpr std::size_t kTexel = texelBytes(kEncoding);
  for (int tz = layers.begin; tz < layers.end; ++tz) {
    for (int ty = 0; ty < slot.y; ++ty) {
      const std::size_t yz = index[1][ty] + index[2][tz];
      for (int tx = 0; tx < slot.x; ++tx, out += kTexel) {
        const std::size_t i = index[0][tx] + yz;
        if constexpr (kEncoding == AtlasEncoding::kValue8) {
          const uint8_t code = static_cast<uint8_t>(code16(i) >> 8);  // v * 257 >> 8 == v
          std::memcpy(out, &code, 1);
        } else if constexpr (isCornerAtlas(kEncoding)) {
          // The codes of kValue8 or kValue16 at the texel and its neighbours one on.
          using Code = std::conditional_t<kEncoding == AtlasEncoding::kCorners8, uint8_t, uint16_t>;
          const std::size_t xs[2] = {index[0][tx], next[0][tx]};
          const std::size_t ys[2] = {index[1][ty], next[1][ty]};
          const std::size_t zs[2] = {index[2][tz], next[2][tz]};
          Code codes[8];
          for (int c = 0; c < 8; ++c) {
            const uint16_t code = code16(xs[c & 1] + ys[c >> 1 & 1] + zs[c >> 2]);
            codes[c] = static_cast<Code>(sizeof(Code) == 1 ? code >> 8 : code);
          }
          std::memcpy(out, codes, sizeof(codes));
        } else if constexpr (kEncoding == AtlasEncoding::kValue16) {
          const uint16_t code = code16(i);
          std::memcpy(out, &code, 2);
        } else if constexpr (kEncoding == AtlasEncoding::kValueFloat) {
          const float value = static_cast<float>(storage(i));
          std::memcpy(out, &value, 4);
        } else if constexpr (kEncoding == AtlasEncoding::kClassified16) {
          // Opacity-weighted (premultiplied) colours interpolate without colour bleeding.
          const glm::dvec4 c = classification.lut->lookup(classification.window.apply(storage(i)));
          const uint16_t codes[4] = {unorm16(c.r * c.a), unorm16(c.g * c.a), unorm16(c.b * c.a), unorm16(c.a)};
          std::memcpy(out, codes, 8);
        } else {
          // Central differences at the voxel, indices clamped (seed 004 eq. 4.4, t = 1).
          const std::size_t x = index[0][tx], y = index[1][ty], z = index[2][tz];
          const double g[3] = {0.5 * (storage(above[0][tx] + y + z) - storage(below[0][tx] + y + z)),
                               0.5 * (storage(x + above[1][ty] + z) - storage(x + below[1][ty] + z)),
                               0.5 * (storage(x + y + above[2][tz]) - storage(x + y + below[2][tz]))};
          if constexpr (kEncoding == AtlasEncoding::kValueGradient16) {
            const uint16_t codes[4] = {code16(i), encodeGradient16(g[0]), encodeGradient16(g[1]),
                                       encodeGradient16(g[2])};
            std::memcpy(out, codes, 8);
          } else {
            const float values[4] = {float(storage(i)), float(g[0]), float(g[1]), float(g[2])};
            std::memcpy(out, values, 16);
          }
        }
      }
    }
  }
}

}  // namespace

void fillSlot(const Volume& volume, const BrickLayout& layout, glm::ivec3 brick, AtlasEncoding encoding,
              std::span<std::byte> out, const Preclassification& classification) {
  fillSlotLayers(volume, layout, brick, encoding, {0, layout.slotExtent().z}, out, classification);
}

void fillSlotLayers(const Volume& volume, const BrickLayout& layout, glm::ivec3 brick, AtlasEncoding encoding,
                    SlotLayers layers, std::span<std::byte> out, const Preclassification& classification) {
  const glm::ivec3 slot = layout.slotExtent();
  if (layers.begin < 0 || layers.end > slot.z || layers.begin >= layers.end) {
    fail("fillSlot: layers [", layers.begin, ", ", layers.end, ") outside the slot's ", slot.z);
  }
  if (out.size() != std::size_t(slot.x) * slot.y * std::size_t(layers.end - layers.begin) * texelBytes(encoding)) {
    fail("fillSlot: wrong slot buffer size");
  }
  if (encoding == AtlasEncoding::kClassified16 && !classification.lut)
    fail("fillSlot: pre-classification without a table");
  const glm::ivec3 first = layout.slotFirstVoxel(brick);
  const double offset = volume.storageOffset();
  const double inverseScale = 1.0 / volume.storageScale();
  auto fill = [&]<typename T>(const VoxelWindow<T>& window) {
    auto run = [&]<AtlasEncoding kEncoding>() {
      fillSlotTyped<kEncoding, T>(window, volume.dims(), first, slot, layers, offset, inverseScale, out.data(),
                                  classification);
    };
    switch (encoding) {
      case AtlasEncoding::kValue8:
        if (volume.type() != VoxelType::kUint8) fail("fillSlot: an R8 atlas holds uint8 volumes only");
        run.template operator()<AtlasEncoding::kValue8>();
        break;
      case AtlasEncoding::kCorners8:
      case AtlasEncoding::kCorners16:
        if (cornerEncoding(volume.type()) != encoding) {
          fail("fillSlot: that corner atlas does not hold ", voxelTypeName(volume.type()), " volumes (cornerEncoding)");
        }
        if (encoding == AtlasEncoding::kCorners8)
          run.template operator()<AtlasEncoding::kCorners8>();
        else
          run.template operator()<AtlasEncoding::kCorners16>();
        break;
      case AtlasEncoding::kValue16: run.template operator()<AtlasEncoding::kValue16>(); break;
      case AtlasEncoding::kValueFloat: run.template operator()<AtlasEncoding::kValueFloat>(); break;
      case AtlasEncoding::kValueGradient16: run.template operator()<AtlasEncoding::kValueGradient16>(); break;
      case AtlasEncoding::kValueGradientFloat: run.template operator()<AtlasEncoding::kValueGradientFloat>(); break;
      case AtlasEncoding::kClassified16: run.template operator()<AtlasEncoding::kClassified16>(); break;
    }
  };
  if (volume.isSparse()) {
    // Every voxel the layers and their central differences read: the voxels of their first
    // and last texels (clamped to the volume, as the tables above clamp them), one further
    // out for the differences, clamped again.
    const glm::ivec3 last = volume.dims() - 1;
    const glm::ivec3 firstVoxel = glm::clamp(first + glm::ivec3(0, 0, layers.begin), glm::ivec3(0), last);
    const glm::ivec3 lastVoxel =
        glm::clamp(first + glm::ivec3(slot.x - 1, slot.y - 1, layers.end - 1), glm::ivec3(0), last);
    const glm::ivec3 lo = glm::clamp(firstVoxel - 1, glm::ivec3(0), last);
    const glm::ivec3 hi = glm::clamp(lastVoxel + 1, glm::ivec3(0), last);
    const glm::ivec3 size = hi - lo + 1;
    std::vector<float> box(std::size_t(size.x) * size.y * size.z);
    volume.readRawBox(lo, size, box);
    fill(VoxelWindow<float>{box, lo, size});
    return;
  }
  volume.visit([&]<typename T>(std::span<const T> voxels) {
    fill(VoxelWindow<T>{voxels, glm::ivec3(0), volume.dims()});
  });
}

}  // namespace voltra
