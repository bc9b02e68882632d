// Bricking: layouts, apron copies, gradient encoding, value ranges and skip plans,
// checked against brute force on small volumes.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

Volume countingVolume(glm::ivec3 dims) {
  Volume volume(dims, VoxelType::kUint16);
  auto v = volume.as<uint16_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = uint16_t((i * 7919u) % 65536u);
  return volume;
}

TEST(BrickLayout, CoversTheVolume) {
  const BrickLayout layout = makeBrickLayout({70, 32, 1}, 32, 1);
  EXPECT_EQ(layout.grid, glm::ivec3(3, 1, 1));
  EXPECT_EQ(layout.slotSize(), 34);
  EXPECT_EQ(layout.brickCoord(layout.brickIndex({2, 0, 0})), glm::ivec3(2, 0, 0));
  EXPECT_THROW(makeBrickLayout({8, 8, 8}, 2, 1), Error);
  EXPECT_THROW(makeBrickLayout({8, 8, 8}, 8, 3), Error);
}

TEST(AtlasLayout, PacksSlotsWithinTheImageLimit) {
  const AtlasLayout small = makeAtlasLayout(10, glm::ivec3(34), 4096);
  EXPECT_GE(small.capacity(), 10u);
  EXPECT_LE(small.capacity(), 18u);
  const AtlasLayout large = makeAtlasLayout(5000, glm::ivec3(34), 4096);
  EXPECT_GE(large.capacity(), 5000u);
  EXPECT_TRUE(glm::all(glm::lessThanEqual(large.extent(), glm::ivec3(4096))));
  // The atlas does not grow with a volume's side: a 10000-voxel-long row of bricks packs.
  const AtlasLayout row = makeAtlasLayout(313, glm::ivec3(34), 4096);
  EXPECT_TRUE(glm::all(glm::lessThanEqual(row.extent(), glm::ivec3(4096))));
  EXPECT_THROW(makeAtlasLayout(121 * 121 * 121, glm::ivec3(34), 4096), Error);
  // Page entries pack slot coordinates in 10 bits: a device allowing more slots per axis
  // (16384 / 10) gets at most kMaxSlotsPerAxis, and fails cleanly past that.
  const AtlasLayout capped = makeAtlasLayout(std::size_t(1500) * 1500, glm::ivec3(10), 16384);
  EXPECT_TRUE(glm::all(glm::lessThanEqual(capped.slots, glm::ivec3(kMaxSlotsPerAxis))));
  EXPECT_GE(capped.capacity(), std::size_t(1500) * 1500);
  EXPECT_THROW(makeAtlasLayout(std::size_t(1024) * 1024 * 1024, glm::ivec3(10), 16384), Error);
}

TEST(FillSlot, CopiesTheBrickAndClampsItsApronAtTheBorder) {
  const Volume volume = countingVolume({19, 11, 7});
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const int slot = layout.slotSize();
  std::vector<std::byte> bytes(std::size_t(slot) * slot * slot * 2);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    const glm::ivec3 brick = layout.brickCoord(b);
    fillSlot(volume, layout, brick, AtlasEncoding::kValue16, bytes);
    for (int z = 0; z < slot; ++z) {
      for (int y = 0; y < slot; ++y) {
        for (int x = 0; x < slot; ++x) {
          const glm::ivec3 voxel = glm::clamp(brick * 8 - 1 + glm::ivec3(x, y, z), glm::ivec3(0), volume.dims() - 1);
          uint16_t code;
          std::memcpy(&code, bytes.data() + 2 * (x + slot * (y + slot * z)), 2);
          ASSERT_EQ(code, volume.as<uint16_t>()[volume.index(voxel.x, voxel.y, voxel.z)])
              << "brick " << b << " texel " << x << "," << y << "," << z;
        }
      }
    }
  }
}

// One slot for the whole volume: its extent is the volume's plus the apron on each side
// (not a cube), and every brick of the layout is in it, at its own index coordinates.
TEST(FillSlot, WholeVolumeSlotHoldsEveryVoxelAndTheClampedApron) {
  const Volume volume = countingVolume({19, 11, 7});
  for (int apron : {1, 2}) {
    const BrickLayout layout = makeBrickLayout(volume.dims(), 8, apron, true);
    const glm::ivec3 slot = layout.slotExtent();
    EXPECT_EQ(slot, volume.dims() + 2 * apron);
    EXPECT_EQ(layout.slotCount(), 1u);
    EXPECT_EQ(layout.brickCount(), 3u * 2u * 1u);
    std::vector<std::byte> bytes(std::size_t(slot.x) * slot.y * slot.z * 2);
    fillSlot(volume, layout, layout.brickCoord(layout.brickCount() - 1), AtlasEncoding::kValue16, bytes);
    for (int z = 0; z < slot.z; ++z) {
      for (int y = 0; y < slot.y; ++y) {
        for (int x = 0; x < slot.x; ++x) {
          const glm::ivec3 voxel = glm::clamp(glm::ivec3(x, y, z) - apron, glm::ivec3(0), volume.dims() - 1);
          uint16_t code;
          std::memcpy(&code, bytes.data() + 2 * (x + slot.x * (y + std::size_t(slot.y) * z)), 2);
          ASSERT_EQ(code, volume.as<uint16_t>()[volume.index(voxel.x, voxel.y, voxel.z)])
              << "apron " << apron << " texel " << x << "," << y << "," << z;
        }
      }
    }
  }
  // A non-cubic slot arranges like any other.
  const AtlasLayout atlas = makeAtlasLayout(1, {21, 13, 9}, 4096);
  EXPECT_EQ(atlas.extent(), glm::ivec3(21, 13, 9));
  EXPECT_THROW(makeAtlasLayout(1, {4097, 13, 9}, 4096), Error);
}

TEST(FillSlot, EncodesCentralDifferencesSoThatZeroIsExact) {
  Volume volume = generateVolume("ramp", {16, 4, 4}, 1.0, VoxelType::kUint8);
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const int slot = layout.slotSize();
  std::vector<std::byte> bytes(std::size_t(slot) * slot * slot * 8);
  fillSlot(volume, layout, {0, 0, 0}, AtlasEncoding::kValueGradient16, bytes);
  const glm::dvec2 decode = gradientDecode(AtlasEncoding::kValueGradient16);
  auto texel = [&](int x, int y, int z) {
    uint16_t codes[4];
    std::memcpy(codes, bytes.data() + 8 * (x + slot * (y + slot * z)), 8);
    return glm::dvec4(codes[0], codes[1], codes[2], codes[3]) / 65535.0;
  };
  const glm::dvec4 inner = texel(4, 2, 2);  // voxel (3, 1, 1)
  const double expectedGx =
      0.5 * (volume.storageValue(volume.index(4, 1, 1)) - volume.storageValue(volume.index(2, 1, 1)));
  EXPECT_NEAR(inner.y * decode.x + decode.y, expectedGx, 1e-5);
  EXPECT_EQ(inner.z * decode.x + decode.y, 0.0);  // no change along y: exactly zero
  EXPECT_EQ(inner.w * decode.x + decode.y, 0.0);
}

TEST(FillSlot, EightBitAtlasHoldsUint8VoxelsExactly) {
  // R8 texels of a uint8 volume are its voxels, aprons clamped as in R16 (whose codes are
  // v * 257, the same unorm value v / 255), in half the bytes; other types are refused.
  Volume volume({19, 11, 7}, VoxelType::kUint8);
  auto v = volume.as<uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = uint8_t((i * 7919u) % 256u);
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const std::size_t texels = std::size_t(layout.slotSize()) * layout.slotSize() * layout.slotSize();
  EXPECT_EQ(valueEncoding(VoxelType::kUint8, false), AtlasEncoding::kValue8);
  EXPECT_EQ(valueEncoding(VoxelType::kUint8, true), AtlasEncoding::kValueGradient16);
  EXPECT_EQ(valueEncoding(VoxelType::kUint16, false), AtlasEncoding::kValue16);
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    std::vector<std::byte> r8(texels * texelBytes(AtlasEncoding::kValue8)), r16(texels * 2);
    ASSERT_EQ(r8.size(), texels);
    fillSlot(volume, layout, layout.brickCoord(b), AtlasEncoding::kValue8, r8);
    fillSlot(volume, layout, layout.brickCoord(b), AtlasEncoding::kValue16, r16);
    for (std::size_t t = 0; t < texels; ++t) {
      uint16_t code16;
      std::memcpy(&code16, &r16[2 * t], 2);
      ASSERT_EQ(uint32_t(r8[t]) * 257u, code16) << "brick " << b << ", texel " << t;
    }
  }
  const Volume wide = countingVolume({19, 11, 7});
  std::vector<std::byte> bytes(texels);
  EXPECT_THROW(fillSlot(wide, layout, {0, 0, 0}, AtlasEncoding::kValue8, bytes), Error);
}

TEST(FillSlot, CornerAtlasHoldsEachCellsEightVoxels) {
  // Texel t of a corner slot holds, in byte i, the voxel at t + (i & 1, i >> 1 & 1, i >> 2)
  // of the slot's voxels, each clamped to the volume on its own (as the R8 slot's apron is):
  // the eight texels a trilinear sample with lowest corner t reads from an R8 slot.
  Volume volume({19, 11, 7}, VoxelType::kUint8);
  auto v = volume.as<uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = uint8_t((i * 7919u) % 256u);
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const int slot = layout.slotSize();
  const std::size_t texels = std::size_t(slot) * slot * slot;
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    const glm::ivec3 brick = layout.brickCoord(b);
    const glm::ivec3 first = brick * layout.brickSize - layout.apron;
    std::vector<std::byte> corners(texels * texelBytes(AtlasEncoding::kCorners8));
    ASSERT_EQ(corners.size(), texels * 8);
    fillSlot(volume, layout, brick, AtlasEncoding::kCorners8, corners);
    for (int z = 0; z < slot; ++z) {
      for (int y = 0; y < slot; ++y) {
        for (int x = 0; x < slot; ++x) {
          const std::size_t t = (std::size_t(z) * slot + y) * slot + x;
          for (int i = 0; i < 8; ++i) {
            const glm::ivec3 voxel = glm::clamp(first + glm::ivec3(x + (i & 1), y + (i >> 1 & 1), z + (i >> 2)),
                                                glm::ivec3(0), volume.dims() - 1);
            const std::size_t index = (std::size_t(voxel.z) * 11 + voxel.y) * 19 + voxel.x;
            ASSERT_EQ(uint8_t(corners[8 * t + i]), v[index]) << "brick " << b << ", texel " << t << ", corner " << i;
          }
        }
      }
    }
  }
  const Volume wide = countingVolume({19, 11, 7});
  std::vector<std::byte> bytes(texels * 8);
  EXPECT_THROW(fillSlot(wide, layout, {0, 0, 0}, AtlasEncoding::kCorners8, bytes), Error);
  EXPECT_EQ(cornerEncoding(VoxelType::kUint8), AtlasEncoding::kCorners8);
  EXPECT_EQ(cornerEncoding(VoxelType::kFloat32), std::nullopt);
}

TEST(FillSlot, SixteenBitCornerAtlasHoldsTheCodesOfTheValueAtlas) {
  // kCorners16 holds, per corner, the 16-bit code a kValue16 texel of that voxel holds
  // (uint16 as is, int16 offset by 32768): corner i of texel t is R16 texel t + offset(i).
  for (const VoxelType type : {VoxelType::kUint16, VoxelType::kInt16}) {
    Volume volume({19, 11, 7}, type);
    for (std::size_t i = 0; i < volume.voxelCount(); ++i) {
      if (type == VoxelType::kUint16)
        volume.as<uint16_t>()[i] = uint16_t((i * 40503u) % 65536u);
      else
        volume.as<int16_t>()[i] = int16_t(int((i * 40503u) % 65536u) - 32768);
    }
    ASSERT_EQ(cornerEncoding(type), AtlasEncoding::kCorners16);
    const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
    const int slot = layout.slotSize();
    const std::size_t texels = std::size_t(slot) * slot * slot;
    for (std::size_t b = 0; b < layout.brickCount(); ++b) {
      std::vector<std::byte> corners(texels * texelBytes(AtlasEncoding::kCorners16)), r16(texels * 2);
      ASSERT_EQ(corners.size(), texels * 16);
      fillSlot(volume, layout, layout.brickCoord(b), AtlasEncoding::kCorners16, corners);
      fillSlot(volume, layout, layout.brickCoord(b), AtlasEncoding::kValue16, r16);
      auto code = [&](int x, int y, int z) {
        uint16_t c;
        std::memcpy(&c, &r16[2 * ((std::size_t(z) * slot + y) * slot + x)], 2);
        return c;
      };
      // Inside the slot the offsets stay in it; the last texel's far corners lie past
      // the slot and are checked against the volume through the brick's neighbours above.
      for (int z = 0; z + 1 < slot; ++z) {
        for (int y = 0; y + 1 < slot; ++y) {
          for (int x = 0; x + 1 < slot; ++x) {
            const std::size_t t = (std::size_t(z) * slot + y) * slot + x;
            for (int i = 0; i < 8; ++i) {
              uint16_t c;
              std::memcpy(&c, &corners[16 * t + 2 * i], 2);
              ASSERT_EQ(c, code(x + (i & 1), y + (i >> 1 & 1), z + (i >> 2)))
                  << "brick " << b << ", texel " << t << ", corner " << i;
            }
          }
        }
      }
    }
    std::vector<std::byte> bytes(texels * 16);
    EXPECT_THROW(fillSlot(volume, layout, {0, 0, 0}, AtlasEncoding::kCorners8, bytes), Error);
  }
  Volume floats({19, 11, 7}, VoxelType::kFloat32);
  const BrickLayout layout = makeBrickLayout(floats.dims(), 8, 1);
  std::vector<std::byte> bytes(std::size_t(layout.slotSize()) * layout.slotSize() * layout.slotSize() * 16);
  EXPECT_THROW(fillSlot(floats, layout, {0, 0, 0}, AtlasEncoding::kCorners16, bytes), Error);
}

TEST(FillSlot, LayersPutTogetherAreTheWholeSlot) {
  // Large bricks go up in slabs of z layers; each slab must hold exactly its layers of the
  // whole slot, central differences across the slab's faces included, dense and sparse.
  const Volume dense = generateVolume("marschner-lobb", {21, 18, 13});
  Volume sparse = Volume::sparse(dense.dims(), 0.0f);
  for (int z = 0; z < 13; ++z)
    for (int y = 0; y < 18; ++y)
      for (int x = 0; x < 21; ++x) sparse.setSparseValue({x, y, z}, float(dense.rawValueAt({x, y, z})));
  const TransferLut lut = bakeTransferLut(TransferFunction::ramp(), 64, 1.0);
  const Preclassification classification{&lut, makeWindowMap(dense, 0.0, 1.0)};
  for (const Volume* volume : {static_cast<const Volume*>(&dense), static_cast<const Volume*>(&sparse)}) {
    const BrickLayout layout = makeBrickLayout(volume->dims(), 16, 1);
    const int slot = layout.slotSize();
    for (AtlasEncoding encoding : {AtlasEncoding::kValue16, AtlasEncoding::kValueFloat, AtlasEncoding::kValueGradient16,
                                   AtlasEncoding::kValueGradientFloat, AtlasEncoding::kClassified16}) {
      const std::size_t layer = std::size_t(slot) * slot * texelBytes(encoding);
      for (glm::ivec3 brick : {glm::ivec3(0), glm::ivec3(1, 1, 0)}) {
        std::vector<std::byte> whole(layer * slot);
        fillSlot(*volume, layout, brick, encoding, whole, classification);
        for (int thickness : {1, 5, 7}) {
          std::vector<std::byte> slabs(whole.size());
          for (int begin = 0; begin < slot; begin += thickness) {
            const SlotLayers layers{begin, std::min(begin + thickness, slot)};
            fillSlotLayers(*volume, layout, brick, encoding, layers,
                           std::span(slabs).subspan(layer * begin, layer * (layers.end - layers.begin)),
                           classification);
          }
          ASSERT_TRUE(slabs == whole) << (volume->isSparse() ? "sparse" : "dense") << ", encoding " << int(encoding)
                                      << ", slabs of " << thickness;
        }
      }
    }
  }
  std::vector<std::byte> bytes(18 * 18 * 2 * 2);
  const BrickLayout layout = makeBrickLayout(dense.dims(), 16, 1);
  EXPECT_THROW(fillSlotLayers(dense, layout, {0, 0, 0}, AtlasEncoding::kValue16, {17, 19}, bytes), Error);
  EXPECT_THROW(fillSlotLayers(dense, layout, {0, 0, 0}, AtlasEncoding::kValue16, {3, 3}, bytes), Error);
  EXPECT_THROW(fillSlotLayers(dense, layout, {0, 0, 0}, AtlasEncoding::kValue16, {0, 3}, bytes), Error);  // size
}

TEST(CellRanges, CoverEveryVoxelATrilinearSampleInTheCellReads) {
  const Volume volume = generateVolume("marschner-lobb", {21, 18, 13});
  const CellRanges cells = computeCellRanges(volume, 4);
  for (int cz = 0; cz < cells.grid.z; ++cz) {
    for (int cy = 0; cy < cells.grid.y; ++cy) {
      for (int cx = 0; cx < cells.grid.x; ++cx) {
        double lo = 1e9, hi = -1e9;
        for (int z = cz * 4 - 1; z <= cz * 4 + 4; ++z) {
          for (int y = cy * 4 - 1; y <= cy * 4 + 4; ++y) {
            for (int x = cx * 4 - 1; x <= cx * 4 + 4; ++x) {
              const glm::ivec3 v = glm::clamp(glm::ivec3(x, y, z), glm::ivec3(0), volume.dims() - 1);
              const double s = volume.storageValue(volume.index(v.x, v.y, v.z));
              lo = std::min(lo, s);
              hi = std::max(hi, s);
            }
          }
        }
        const std::size_t c = cells.cellIndex({cx, cy, cz});
        ASSERT_FLOAT_EQ(cells.min[c], float(lo));
        ASSERT_FLOAT_EQ(cells.max[c], float(hi));
      }
    }
  }
}

TEST(EmptySpace, SkipsBricksOnlyWhereTheTableIsTransparent) {
  // A sphere in a 32^3 volume with 8^3 bricks: outer bricks are empty under a TF that
  // is transparent below 0.3.
  const Volume volume = generateVolume("sphere", {32, 32, 32});
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const CellRanges cells = computeCellRanges(volume, 4);
  const TransferLut lut =
      bakeTransferLut(TransferFunction({{0.0, {1, 1, 1, 0}}, {0.3, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}), 256, 1.0);
  const WindowMap window = makeWindowMap(volume, 0.0, 1.0);
  const BrickPlan plan =
      planBricks(layout, cells, {.rule = SkipRule::kTransparent, .lut = &lut, .window = window}, true);
  std::size_t resident = 0;
  for (std::size_t b = 0; b < layout.brickCount(); ++b) {
    // Brute force: does any voxel a sample in this brick reads map to non-zero opacity?
    const glm::ivec3 brick = layout.brickCoord(b);
    double hi = 0.0;
    for (int z = brick.z * 8 - 1; z <= brick.z * 8 + 8; ++z)
      for (int y = brick.y * 8 - 1; y <= brick.y * 8 + 8; ++y)
        for (int x = brick.x * 8 - 1; x <= brick.x * 8 + 8; ++x) {
          const glm::ivec3 v = glm::clamp(glm::ivec3(x, y, z), glm::ivec3(0), volume.dims() - 1);
          hi = std::max(hi, volume.storageValue(volume.index(v.x, v.y, v.z)));
        }
    const bool visible = lut.maxOpacity(0.0, window.apply(hi)) > 0.0;
    EXPECT_EQ(bool(plan.resident[b]), visible) << "brick " << b;
    resident += visible;
  }
  EXPECT_EQ(plan.residentCount, resident);
  EXPECT_LT(resident, layout.brickCount());  // the test must skip something
  EXPECT_GT(resident, 0u);
  const BrickPlan all =
      planBricks(layout, cells, {.rule = SkipRule::kTransparent, .lut = &lut, .window = window}, false);
  EXPECT_EQ(all.residentCount, layout.brickCount());
}

TEST(EmptySpace, IsosurfaceSkipsBricksOnOneSideAndRecordsTheSide) {
  const Volume volume = generateVolume("ramp", {32, 8, 8});
  const BrickLayout layout = makeBrickLayout(volume.dims(), 8, 1);
  const CellRanges cells = computeCellRanges(volume, 8);
  const WindowMap window = makeWindowMap(volume, 0.0, 1.0);
  const BrickPlan plan = planBricks(layout, cells, {.rule = SkipRule::kIsoRange, .window = window, .iso = 0.4}, true);
  // Ramp (x + 0.5) / 32: iso 0.4 lies between voxels 12 and 13, in brick 1.
  EXPECT_EQ(plan.resident[0], 0);
  EXPECT_EQ(plan.aboveIso[0], 0);
  EXPECT_EQ(plan.resident[1], 1);
  EXPECT_EQ(plan.resident[2], 0);
  EXPECT_EQ(plan.aboveIso[2], 1);
  EXPECT_EQ(plan.resident[3], 0);
}

}  // namespace
}  // namespace voltra
