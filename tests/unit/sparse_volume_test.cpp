// Sparse volumes (Volume::sparse, OpenVDB's storage): every consumer must see exactly what
// it sees in the dense volume holding the same values: voxels, boxes, ranges, histograms,
// cell ranges for empty-space skipping, and the bytes of every atlas slot.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra {
namespace {

// Dims not multiples of the block size; stored blocks, a constant box other than the
// background, and single voxels, some on the far faces.
struct Twins {
  Volume sparse = Volume::sparse({37, 29, 23}, 0.25f);
  Volume dense{glm::ivec3(37, 29, 23), VoxelType::kFloat32};

  Twins() {
    auto values = dense.as<float>();
    std::fill(values.begin(), values.end(), 0.25f);
    auto set = [&](glm::ivec3 i, float v) {
      sparse.setSparseValue(i, v);
      values[dense.index(i.x, i.y, i.z)] = v;
    };
    for (int z = 3; z < 14; ++z)
      for (int y = 5; y < 12; ++y)
        for (int x = 9; x < 30; ++x) set({x, y, z}, float(std::sin(0.3 * x + 0.2 * y) + 0.05 * z));
    sparse.fillSparseBox({16, 16, 8}, {33, 29, 23}, 1.5f);  // reaches the far faces in y and z
    for (int z = 8; z < 23; ++z)
      for (int y = 16; y < 29; ++y)
        for (int x = 16; x < 33; ++x) values[dense.index(x, y, z)] = 1.5f;
    set({36, 28, 22}, -2.0f);
    set({0, 0, 0}, 3.0f);
    set({36, 0, 11}, 0.75f);
  }
};

TEST(SparseVolume, VoxelsBoxesAndRangesMatchTheDenseTwin) {
  Twins t;
  EXPECT_TRUE(t.sparse.isSparse());
  EXPECT_FALSE(t.dense.isSparse());
  const glm::ivec3 d = t.dense.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        ASSERT_EQ(t.sparse.rawValueAt({x, y, z}), t.dense.rawValueAt({x, y, z})) << x << " " << y << " " << z;
  EXPECT_EQ(t.sparse.range().min, t.dense.range().min);
  EXPECT_EQ(t.sparse.range().max, t.dense.range().max);
  const glm::ivec3 lo(5, 3, 2), size(30, 26, 21);
  std::vector<float> a(std::size_t(size.x) * size.y * size.z), b(a.size());
  t.sparse.readRawBox(lo, size, a);
  t.dense.readRawBox(lo, size, b);
  EXPECT_EQ(a, b);
  const ValueRange r = t.sparse.rawRangeOfBox({30, 20, 15}, {36, 28, 22});
  EXPECT_EQ(r.min, -2.0);
  EXPECT_EQ(r.max, 1.5);
  // Less storage than the dense twin: most blocks stay constants.
  EXPECT_LT(t.sparse.storageBytes(), t.dense.storageBytes());
  EXPECT_LT(t.sparse.storedBlockCount(), 5u * 4u * 3u);
}

TEST(SparseVolume, ValueHistogramCountsEveryVoxelOnce) {
  Twins t;
  std::map<double, std::uint64_t> sparse, dense;
  t.sparse.forEachValue([&](double v, std::uint64_t n) { sparse[v] += n; });
  t.dense.forEachValue([&](double v, std::uint64_t n) { dense[v] += n; });
  EXPECT_EQ(sparse, dense);
}

TEST(SparseVolume, CellRangesAndAtlasSlotsMatchTheDenseTwin) {
  Twins t;
  for (int margin : {1, 3}) {
    const CellRanges s = computeCellRanges(t.sparse, 8, margin);
    const CellRanges d = computeCellRanges(t.dense, 8, margin);
    EXPECT_EQ(s.min, d.min) << "margin " << margin;
    EXPECT_EQ(s.max, d.max) << "margin " << margin;
  }
  const TransferLut lut =
      bakeTransferLut(TransferFunction({{0.0, {0.1, 0.2, 0.9, 0.0}}, {1.0, {1.0, 0.8, 0.3, 0.7}}}), 256, 0.5);
  const Preclassification classification{&lut, makeWindowMap(t.dense, -2.0, 3.0)};
  for (int brickSize : {8, 16}) {
    for (int apron : {1, 2}) {
      const BrickLayout layout = makeBrickLayout(t.dense.dims(), brickSize, apron);
      for (AtlasEncoding encoding :
           {AtlasEncoding::kValueFloat, AtlasEncoding::kValueGradientFloat, AtlasEncoding::kValue16,
            AtlasEncoding::kValueGradient16, AtlasEncoding::kClassified16}) {
        const std::size_t bytes =
            std::size_t(layout.slotSize()) * layout.slotSize() * layout.slotSize() * texelBytes(encoding);
        std::vector<std::byte> s(bytes), d(bytes);
        for (std::size_t b = 0; b < layout.brickCount(); ++b) {
          fillSlot(t.sparse, layout, layout.brickCoord(b), encoding, s, classification);
          fillSlot(t.dense, layout, layout.brickCoord(b), encoding, d, classification);
          ASSERT_TRUE(s == d) << "brick " << b << " of " << brickSize << "^3, apron " << apron << ", encoding "
                              << int(encoding);
        }
      }
    }
  }
}

TEST(SparseVolume, NonFiniteVoxelsAndConstantsBecomeTheMinimum) {
  Volume v = Volume::sparse({20, 10, 10}, 0.0f);
  v.setSparseValue({3, 3, 3}, std::numeric_limits<float>::quiet_NaN());
  v.setSparseValue({4, 3, 3}, -1.0f);
  v.fillSparseBox({8, 0, 0}, {16, 8, 8}, std::numeric_limits<float>::infinity());  // one whole block
  EXPECT_EQ(v.sanitizeNonFinite(), 1u + 512u);
  EXPECT_EQ(v.rawValueAt({3, 3, 3}), -1.0);
  EXPECT_EQ(v.rawValueAt({9, 1, 1}), -1.0);
  EXPECT_EQ(v.range().min, -1.0);
  EXPECT_EQ(v.range().max, 0.0);
}

// The default window of a sparse grid comes from its non-background voxels: counting the
// inactive space would put both percentiles on the background (and fall back to the range).
TEST(SparseVolume, DefaultWindowIgnoresTheBackground) {
  Volume v = Volume::sparse({64, 64, 64}, 0.0f);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) v.setSparseValue({x + 20, y + 20, z + 20}, 0.2f + 0.6f * float(x) / 15.0f);
  Scene scene;  // a file scene: the window comes from the data
  resolveDefaults(scene, v);
  ASSERT_TRUE(scene.window);
  EXPECT_GT(scene.window->x, 0.19);
  EXPECT_LT(scene.window->y, 0.81);
  EXPECT_GT(scene.window->y, 0.7);
}

TEST(SparseVolume, DenseAccessorsRefuseIt) {
  const Volume v = Volume::sparse({8, 8, 8}, 0.0f);
  EXPECT_THROW(v.as<float>(), Error);
  EXPECT_THROW(v.bytes(), Error);
  EXPECT_THROW(Volume::sparse({0, 4, 4}, 0.0f), Error);
  EXPECT_THROW(Volume::sparse({2000000000, 2000000000, 2000000000}, 0.0f), Error);  // 8e27 voxels
}

}  // namespace
}  // namespace voltra
