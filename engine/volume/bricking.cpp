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

uint16_t unorm16(double v) { return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 65535.0)); }

// Signed gradient in [-0.5, 0.5] -> unorm16 with 0 at code 32767.
uint16_t encodeGradient16(double g) {
  return static_cast<uint16_t>(std::clamp(std::lround(32767.0 + g * 65534.0), 0l, 65535l));
}

}  // namespace

BrickLayout makeBrickLayout(glm::ivec3 volumeDims, int brickSize, int apron) {
  if (brickSize < 4 || brickSize > 256) fail("brick_size must be in [4, 256], got ", brickSize);
  if (apron < 1 || apron > 2) fail("brick apron must be 1 or 2, got ", apron);
  BrickLayout layout;
  layout.volumeDims = volumeDims;
  layout.brickSize = brickSize;
  layout.apron = apron;
  layout.grid = {ceilDiv(volumeDims.x, brickSize), ceilDiv(volumeDims.y, brickSize), ceilDiv(volumeDims.z, brickSize)};
  return layout;
}

CellRanges computeCellRanges(const Volume& volume, int cellSize) {
  CellRanges ranges;
  ranges.cellSize = cellSize;
  const glm::ivec3 dims = volume.dims();
  ranges.grid = {ceilDiv(dims.x, cellSize), ceilDiv(dims.y, cellSize), ceilDiv(dims.z, cellSize)};
  const std::size_t cells = std::size_t(ranges.grid.x) * ranges.grid.y * ranges.grid.z;
  ranges.min.assign(cells, std::numeric_limits<float>::max());
  ranges.max.assign(cells, std::numeric_limits<float>::lowest());

  const double offset = volume.storageOffset();
  const double inverseScale = 1.0 / volume.storageScale();
  volume.visit([&]<typename T>(std::span<const T> voxels) {
  // Each cell scans its widened footprint [c*C - 1, (c+1)*C]; cells are independent.
#pragma omp parallel for schedule(dynamic)
  for (int cz = 0; cz < ranges.grid.z; ++cz) {
    const int z0 = std::max(cz * cellSize - 1, 0), z1 = std::min((cz + 1) * cellSize, dims.z - 1);
    for (int cy = 0; cy < ranges.grid.y; ++cy) {
      const int y0 = std::max(cy * cellSize - 1, 0), y1 = std::min((cy + 1) * cellSize, dims.y - 1);
      for (int cx = 0; cx < ranges.grid.x; ++cx) {
        const int x0 = std::max(cx * cellSize - 1, 0), x1 = std::min((cx + 1) * cellSize, dims.x - 1);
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

AtlasLayout makeAtlasLayout(std::size_t slotCount, int slotSize, int maxDimension) {
  const int perAxis = maxDimension / slotSize;
  if (perAxis < 1) fail("an atlas slot of ", slotSize, " texels exceeds maxImageDimension3D=", maxDimension);
  slotCount = std::max<std::size_t>(slotCount, 1);
  AtlasLayout layout;
  layout.slotSize = slotSize;
  layout.slots.x = std::min(perAxis, int(std::ceil(std::cbrt(double(slotCount)))));
  layout.slots.y = std::min(perAxis, int(std::ceil(std::sqrt(double(slotCount) / layout.slots.x))));
  const std::size_t perLayer = std::size_t(layout.slots.x) * layout.slots.y;
  const std::size_t layers = (slotCount + perLayer - 1) / perLayer;
  if (layers > std::size_t(perAxis)) {
    fail(slotCount, " bricks of ", slotSize, "^3 texels do not fit one atlas within maxImageDimension3D=", maxDimension);
  }
  layout.slots.z = int(layers);
  return layout;
}

std::size_t texelBytes(AtlasEncoding encoding) {
  switch (encoding) {
    case AtlasEncoding::kValue16: return 2;
    case AtlasEncoding::kValueFloat: return 4;
    case AtlasEncoding::kValueGradient16: case AtlasEncoding::kClassified16: return 8;
    case AtlasEncoding::kValueGradientFloat: return 16;
  }
  return 0;
}

AtlasEncoding valueEncoding(VoxelType type, bool withGradient) {
  if (type == VoxelType::kFloat32) return withGradient ? AtlasEncoding::kValueGradientFloat : AtlasEncoding::kValueFloat;
  return withGradient ? AtlasEncoding::kValueGradient16 : AtlasEncoding::kValue16;
}

glm::dvec2 gradientDecode(AtlasEncoding encoding) {
  if (encoding == AtlasEncoding::kValueGradient16) return {65535.0 / 65534.0, -32767.0 / 65534.0};
  return {1.0, 0.0};
}

WindowMap makeWindowMap(const Volume& volume, double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) fail("window [", lo, ", ", hi, "] must have lo < hi");
  // windowed = (raw - lo) / (hi - lo), raw = offset + s * scale
  const double width = hi - lo;
  return {volume.storageScale() / width, (volume.storageOffset() - lo) / width};
}

void fillSlot(const Volume& volume, const BrickLayout& layout, glm::ivec3 brick, AtlasEncoding encoding,
              std::span<std::byte> out, const Preclassification& classification) {
  const int slot = layout.slotSize();
  if (out.size() != std::size_t(slot) * slot * slot * texelBytes(encoding)) fail("fillSlot: wrong slot buffer size");
  if (encoding == AtlasEncoding::kClassified16 && !classification.lut) fail("fillSlot: pre-classification without a table");
  const glm::ivec3 dims = volume.dims();
  const glm::ivec3 first = brick * layout.brickSize - layout.apron;
  const double offset = volume.storageOffset();
  const double inverseScale = 1.0 / volume.storageScale();
  const std::size_t texelSize = texelBytes(encoding);

  volume.visit([&]<typename T>(std::span<const T> voxels) {
    auto storage = [&](std::size_t i) { return (double(voxels[i]) - offset) * inverseScale; };
    auto code16 = [&](std::size_t i) -> uint16_t {
      if constexpr (std::is_same_v<T, uint8_t>) return static_cast<uint16_t>(voxels[i] * 257u);
      else if constexpr (std::is_same_v<T, uint16_t>) return voxels[i];
      else if constexpr (std::is_same_v<T, int16_t>) return static_cast<uint16_t>(int(voxels[i]) + 32768);
      else return unorm16(storage(i));
    };
    const std::size_t strideY = std::size_t(dims.x);
    const std::size_t strideZ = std::size_t(dims.x) * dims.y;
    std::size_t texel = 0;
    for (int tz = 0; tz < slot; ++tz) {
      // The voxel a texel copies; beyond the border the edge voxel (clamp to edge).
      const int z = std::clamp(first.z + tz, 0, dims.z - 1);
      const std::size_t zm = std::size_t(std::max(z - 1, 0)) * strideZ, zp = std::size_t(std::min(z + 1, dims.z - 1)) * strideZ;
      for (int ty = 0; ty < slot; ++ty) {
        const int y = std::clamp(first.y + ty, 0, dims.y - 1);
        const std::size_t ym = std::size_t(std::max(y - 1, 0)) * strideY, yp = std::size_t(std::min(y + 1, dims.y - 1)) * strideY;
        const std::size_t row = std::size_t(y) * strideY + std::size_t(z) * strideZ;
        for (int tx = 0; tx < slot; ++tx, ++texel) {
          const int x = std::clamp(first.x + tx, 0, dims.x - 1);
          const std::size_t i = row + x;
          std::byte* target = out.data() + texel * texelSize;
          switch (encoding) {
            case AtlasEncoding::kValue16: {
              const uint16_t code = code16(i);
              std::memcpy(target, &code, 2);
              break;
            }
            case AtlasEncoding::kValueFloat: {
              const float s = static_cast<float>(storage(i));
              std::memcpy(target, &s, 4);
              break;
            }
            case AtlasEncoding::kValueGradient16:
            case AtlasEncoding::kValueGradientFloat: {
              // Central differences at the voxel, indices clamped (seed 004 eq. 4.4, t = 1).
              const std::size_t xm = std::size_t(std::max(x - 1, 0)), xp = std::size_t(std::min(x + 1, dims.x - 1));
              const std::size_t yz = std::size_t(z) * strideZ, xz = std::size_t(z) * strideZ + x, xy = std::size_t(y) * strideY + x;
              const double g[3] = {0.5 * (storage(xp + std::size_t(y) * strideY + yz) - storage(xm + std::size_t(y) * strideY + yz)),
                                   0.5 * (storage(yp + xz) - storage(ym + xz)),
                                   0.5 * (storage(zp + xy) - storage(zm + xy))};
              if (encoding == AtlasEncoding::kValueGradient16) {
                const uint16_t codes[4] = {code16(i), encodeGradient16(g[0]), encodeGradient16(g[1]), encodeGradient16(g[2])};
                std::memcpy(target, codes, 8);
              } else {
                const float values[4] = {float(storage(i)), float(g[0]), float(g[1]), float(g[2])};
                std::memcpy(target, values, 16);
              }
              break;
            }
            case AtlasEncoding::kClassified16: {
              // Opacity-weighted (premultiplied) colours interpolate without colour bleeding.
              const glm::dvec4 c = classification.lut->lookup(classification.window.apply(storage(i)));
              const uint16_t codes[4] = {unorm16(c.r * c.a), unorm16(c.g * c.a), unorm16(c.b * c.a), unorm16(c.a)};
              std::memcpy(target, codes, 8);
              break;
            }
          }
        }
      }
    }
  });
}

}  // namespace voltra
