// Formats without a file in ../shared/data, made here: raw of every stored type (with a
// sidecar, byte order, header bytes, components), NIfTI-2, OpenVDB, image stacks (and
// folders of images that are none) and multi-page TIFF, read back voxel for voxel.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include <OpenImageIO/imageio.h>

#include "io/vdb_reader.hpp"
#include "io_test_support.hpp"
#include "volume/generate.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

class Formats : public ScratchTest {};

template <typename T>
std::vector<T> ramp(std::size_t n, double lo, double hi) {
  std::vector<T> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<T>(lo + (hi - lo) * double(i) / double(n - 1));
  return values;
}

TEST_F(Formats, RawTypesConvertToTheFourVolumeTypesKeepingTheRange) {
  const std::size_t n = 6 * 5 * 4;
  struct Case {
    const char* type;
    VoxelType memory;
    std::vector<char> bytes;
    double lo, hi;
  };
  auto bytesOf = [](const auto& values) {
    std::vector<char> out(values.size() * sizeof(values[0]));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
  };
  const std::vector<Case> cases = {
      {"int8", VoxelType::kInt16, bytesOf(ramp<int8_t>(n, -128, 127)), -128, 127},
      {"uint32", VoxelType::kFloat32, bytesOf(ramp<uint32_t>(n, 0, 4e9)), 0, 4e9},
      {"int32", VoxelType::kFloat32, bytesOf(ramp<int32_t>(n, -2e9, 2e9)), -2e9, 2e9},
      {"float64", VoxelType::kFloat32, bytesOf(ramp<double>(n, -5.5, 1e6)), -5.5, 1e6},
      {"uint16", VoxelType::kUint16, bytesOf(ramp<uint16_t>(n, 0, 65535)), 0, 65535},
  };
  for (const Case& c : cases) {
    const fs::path raw = writeBytes(std::string(c.type) + ".raw", c.bytes);
    const io::LoadedVolume loaded = load({{"file", raw.string()}, {"dims", {6, 5, 4}}, {"type", c.type}});
    EXPECT_EQ(loaded.volume.type(), c.memory) << c.type;
    EXPECT_EQ(loaded.info.fileType, c.type);
    const ValueRange range = loaded.volume.range();
    EXPECT_NEAR(range.min, c.lo, std::abs(c.lo) * 1e-6 + 1e-9) << c.type;
    EXPECT_NEAR(range.max, c.hi, std::abs(c.hi) * 1e-6) << c.type;
    EXPECT_NEAR(loaded.volume.rawValue(n / 2), c.lo + (c.hi - c.lo) * double(n / 2) / double(n - 1),
                std::abs(c.hi) * 1e-6 + 1)
        << c.type;
  }
}

TEST_F(Formats, SidecarGivesGeometryByteOrderHeaderAndComponent) {
  // 4 x 3 x 2 voxels of two big-endian uint16 components after a 16-byte header.
  std::vector<char> bytes(16, 'H');
  for (int i = 0; i < 24; ++i) {
    for (int c = 0; c < 2; ++c) {
      const uint16_t v = uint16_t(1000 * c + i);
      bytes.push_back(char(v >> 8));
      bytes.push_back(char(v & 0xff));
    }
  }
  const fs::path raw = writeBytes("two.raw", bytes);
  writeText("two.raw.json", R"({"dims": [4, 3, 2], "type": "uint16", "components": 2, "endianness": "big",
    "header_bytes": 16, "spacing": [0.5, 0.5, 2], "origin": [1, 2, 3], "modality": "CT"})");
  const io::LoadedVolume second = load({{"file", raw.string()}, {"component", 1}});
  EXPECT_EQ(second.info.format, "raw (sidecar)");
  EXPECT_EQ(second.volume.dims(), glm::ivec3(4, 3, 2));
  for (int i = 0; i < 24; ++i) ASSERT_EQ(second.volume.as<uint16_t>()[i], 1000 + i);
  EXPECT_EQ(second.volume.spacing, glm::dvec3(0.5, 0.5, 2));
  EXPECT_EQ(second.volume.origin, glm::dvec3(1, 2, 3));
  EXPECT_EQ(second.info.modality, "CT");
  // Without a component choice, two components are refused with a way out.
  expectLoadError({{"file", raw.string()}}, {"two.raw", "2 components per voxel", "volume.component"});
  // Scene keys win over the sidecar: little-endian from byte 16 reads other values.
  const io::LoadedVolume little = load({{"file", raw.string()}, {"component", 0}, {"endianness", "little"}});
  EXPECT_EQ(little.volume.as<uint16_t>()[1], uint16_t(1 << 8));
}

TEST_F(Formats, SidecarErrorsNameTheSidecarAndTheKey) {
  const fs::path raw = writeBytes("a.raw", std::vector<char>(64, 0));
  writeText("a.raw.json", R"({"dims": [4, 4, 4], "type": "uint8", "spacings": [1, 1, 1]})");
  expectLoadError({{"file", raw.string()}}, {"a.raw.json", "spacings: unknown key"});
  writeText("a.raw.json", R"({"dims": [4, 4], "type": "uint8"})");
  expectLoadError({{"file", raw.string()}}, {"a.raw.json", "dims"});
  writeText("a.raw.json", R"({"dims": [4, 4, 4], "type": "uint12"})");
  expectLoadError({{"file", raw.string()}}, {"a.raw.json", "uint12"});
  writeText("a.raw.json", R"({"dims": [4, 4, 4], "type": "uint8")");
  expectLoadError({{"file", raw.string()}}, {"a.raw.json", "not valid JSON"});
}

// A NIfTI-2 header by the layout of nifti2.h (540 bytes, little-endian) + 4 extension bytes.
std::vector<char> nifti2(glm::ivec3 dims, int16_t datatype, int16_t bitpix, const std::array<double, 12>& srow,
                         double slope, double intercept) {
  std::vector<char> h(544, 0);
  auto put = [&](std::size_t offset, auto value) { std::memcpy(h.data() + offset, &value, sizeof(value)); };
  put(0, int32_t(540));
  std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
  put(12, datatype);
  put(14, bitpix);
  put(16, int64_t(3));
  for (int i = 0; i < 3; ++i) put(24 + 8 * i, int64_t(dims[i]));
  for (int i = 3; i < 7; ++i) put(24 + 8 * i, int64_t(1));
  put(104, 1.0);
  for (int i = 0; i < 3; ++i)
    put(112 + 8 * i, std::sqrt(srow[i] * srow[i] + srow[4 + i] * srow[4 + i] + srow[8 + i] * srow[8 + i]));
  put(168, int64_t(544));
  put(176, slope);
  put(184, intercept);
  put(344, int32_t(0));  // qform_code
  put(348, int32_t(1));  // sform_code: scanner
  for (int i = 0; i < 12; ++i) put(400 + 8 * i, srow[i]);
  return h;
}

TEST_F(Formats, Nifti2WithShearAndRescale) {
  const glm::ivec3 dims(5, 4, 3);
  const std::array<double, 12> srow = {2, 0, 0, 10, 0, 2, 0.5, 20, 0, 0, 3, 30};  // j axis tilted into z
  std::vector<char> bytes = nifti2(dims, 4 /* int16 */, 16, srow, 2.0, -1000.0);
  const auto values = ramp<int16_t>(60, -5, 54);
  bytes.insert(bytes.end(), reinterpret_cast<const char*>(values.data()),
               reinterpret_cast<const char*>(values.data() + 60));
  const io::LoadedVolume loaded = loadFile(writeBytes("v2.nii", bytes));
  EXPECT_EQ(loaded.info.format, "NIfTI-2");
  EXPECT_EQ(loaded.volume.type(), VoxelType::kFloat32);  // rescaled
  for (int i = 0; i < 60; ++i) ASSERT_FLOAT_EQ(loaded.volume.as<float>()[i], float(values[i] * 2.0 - 1000.0));
  const glm::dmat3 a = loaded.volume.indexToWorld();
  EXPECT_NEAR(a[1].x, 0.0, 1e-12);
  EXPECT_NEAR(a[1].y, -2.0, 1e-12);  // RAS -> LPS
  EXPECT_NEAR(a[1].z, 0.0, 1e-12);
  EXPECT_NEAR(a[2].y, -0.5, 1e-12);
  const glm::dvec3 centre0 = loaded.volume.origin + a * glm::dvec3(0.5);
  EXPECT_NEAR(centre0.x, -10, 1e-12);
  EXPECT_NEAR(centre0.y, -20, 1e-12);
  EXPECT_NEAR(centre0.z, 30, 1e-12);
  EXPECT_TRUE(loaded.info.patientFrame);  // sform_code 1: scanner-based patient space
  // With neither code set, pixdim alone places the volume: no patient orientation.
  std::vector<char> unoriented = bytes;
  std::memset(unoriented.data() + 348, 0, 4);
  EXPECT_FALSE(loadFile(writeBytes("pixdim.nii", unoriented)).info.patientFrame);
  // A truncated copy is refused, naming the file.
  bytes.resize(bytes.size() - 7);
  expectFileError(writeBytes("short.nii", bytes), {"ends after", "needs"});
}

TEST_F(Formats, OpenVdbReadsTheActiveBoundingBoxSparsely) {
  Volume dense(glm::ivec3(20, 16, 12), VoxelType::kFloat32);
  auto v = dense.as<float>();
  for (int z = 3; z < 9; ++z) {
    for (int y = 2; y < 10; ++y) {
      for (int x = 5; x < 15; ++x) v[dense.index(x, y, z)] = float(x + 10 * y + 100 * z);
    }
  }
  dense.spacing = {0.5, 0.5, 0.25};
  dense.origin = {1, 2, 3};
  const fs::path file = this->file("blob.vdb");
  io::writeVdb(dense, file);
  const io::LoadedVolume loaded = loadFile(file);
  EXPECT_EQ(loaded.info.format, "OpenVDB");
  EXPECT_TRUE(loaded.volume.isSparse());
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(10, 8, 6));  // the active box only
  for (int z = 0; z < 6; ++z) {
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 10; ++x) {
        ASSERT_EQ(loaded.volume.rawValueAt({x, y, z}), float(x + 5 + 10 * (y + 2) + 100 * (z + 3)));
      }
    }
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(loaded.volume.spacing[i], dense.spacing[i], 1e-12);
  // Voxel (5, 2, 3) of the dense volume is voxel 0 of the box: same world position.
  const glm::dvec3 expected = dense.origin + dense.indexToWorld() * glm::dvec3(5, 2, 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(loaded.volume.origin[i], expected[i], 1e-9);
}

// Two small blobs at opposite corners of a box of a billion voxels, and a constant region
// stored by OpenVDB as tiles: the volume costs its block table and a few blocks, not the
// 4 GiB of the dense box.
TEST_F(Formats, OpenVdbSparseGridCostsItsActiveBlocksOnly) {
  const glm::ivec3 dims(1024, 768, 1280);
  Volume sparse = Volume::sparse(dims, 0.0f);
  for (int z = 0; z < 12; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) {
        sparse.setSparseValue({x + 3, y + 5, z + 7}, 1.0f + float(x));
        sparse.setSparseValue({dims.x - 12 + x, dims.y - 12 + y, dims.z - 12 + z}, 2.0f + float(y));
      }
  sparse.fillSparseBox({512, 256, 384}, {640, 384, 512}, 0.5f);
  const fs::path file = this->file("sparse.vdb");
  io::writeVdb(sparse, file);
  const io::LoadedVolume loaded = loadFile(file);
  const Volume& volume = loaded.volume;
  ASSERT_TRUE(volume.isSparse());
  ASSERT_EQ(volume.dims(), glm::ivec3(dims.x - 3, dims.y - 5, dims.z - 7));  // from the first blob's corner
  EXPECT_LT(volume.storageBytes(), std::size_t(48) << 20) << "a sparse grid was stored densely";
  EXPECT_EQ(volume.rawValueAt({0, 0, 0}), 1.0);
  EXPECT_EQ(volume.rawValueAt({11, 0, 0}), 12.0);
  EXPECT_EQ(volume.rawValueAt(volume.dims() - 1), 2.0f + 11.0f);
  EXPECT_EQ(volume.rawValueAt({600 - 3, 300 - 5, 400 - 7}), 0.5);
  EXPECT_EQ(volume.rawValueAt({100, 100, 100}), 0.0);
  EXPECT_EQ(volume.range().min, 0.0);
  EXPECT_EQ(volume.range().max, 13.0);
}

// Broken OpenVDB files: one line naming the file, never a crash or a half-read grid.
TEST_F(Formats, BrokenOpenVdbFilesAreRefusedCleanly) {
  Volume blob = Volume::sparse({40, 40, 40}, 0.0f);
  for (int z = 10; z < 30; ++z)
    for (int y = 10; y < 30; ++y)
      for (int x = 10; x < 30; ++x) blob.setSparseValue({x, y, z}, float(x + y + z));
  const fs::path good = this->file("good.vdb");
  io::writeVdb(blob, good);
  std::vector<char> bytes = readBytes(good);
  ASSERT_GT(bytes.size(), 1000u);
  std::vector<char> half(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
  expectFileError(writeBytes("half.vdb", half), {"OpenVDB file", "half.vdb"});
  std::vector<char> header(bytes.begin(), bytes.begin() + 16);
  expectFileError(writeBytes("header.vdb", header), {"OpenVDB file", "header.vdb"});
  const fs::path empty = this->file("empty.vdb");
  io::writeVdb(Volume::sparse({8, 8, 8}, 0.0f), empty);
  expectFileError(empty, {"OpenVDB file", "no active voxels"});
}

void writeImage(const fs::path& path, int width, int height, const std::vector<uint16_t>& pixels) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::UINT16)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, pixels.data()));
  ASSERT_TRUE(out->close());
}

TEST_F(Formats, ImageStackInNaturalOrder) {
  const fs::path stack = file("stack");
  fs::create_directories(stack);
  // Slices 1..11 by name: "slice10" must come after "slice9", not after "slice1".
  for (int z : {7, 1, 10, 3, 11, 2, 9, 5, 4, 8, 6}) {
    std::vector<uint16_t> pixels(8 * 6);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint16_t(z * 1000 + i);
    writeImage(stack / ("slice" + std::to_string(z) + ".png"), 8, 6, pixels);
  }
  const io::LoadedVolume loaded = load({{"file", stack.string()}, {"spacing", {1, 1, 2}}});
  EXPECT_EQ(loaded.info.format, "image stack");
  EXPECT_EQ(loaded.info.files, 11u);
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(8, 6, 11));
  for (int z = 0; z < 11; ++z)
    ASSERT_EQ(loaded.volume.as<uint16_t>()[loaded.volume.index(3, 2, z)], (z + 1) * 1000 + 19) << z;
  EXPECT_EQ(loaded.volume.spacing.z, 2.0);
  // A slice of another size is refused, naming both.
  writeImage(stack / "slice12.png", 9, 6, std::vector<uint16_t>(54, 0));
  expectLoadError({{"file", stack.string()}}, {"slice12.png", "9x6", "8x6"});
}

// A folder of unrelated pictures (a colour photo first) does not form a stack: that is
// what the refusal says, before any word about the photo's colour channels.
TEST_F(Formats, UnrelatedImagesAreNotAStack) {
  const fs::path folder = file("pictures");
  fs::create_directories(folder);
  auto out = OIIO::ImageOutput::create((folder / "a-photo.png").string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open((folder / "a-photo.png").string(), OIIO::ImageSpec(12, 9, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, std::vector<uint8_t>(12 * 9 * 3, 200).data()));
  ASSERT_TRUE(out->close());
  writeImage(folder / "b-scan.png", 7, 5, std::vector<uint16_t>(35, 1));
  writeImage(folder / "c-logo.png", 16, 16, std::vector<uint16_t>(256, 2));
  try {
    loadFile(folder);
    ADD_FAILURE() << "unrelated images were stacked";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("do not form a stack: their sizes differ"), std::string::npos) << message;
    EXPECT_NE(message.find("7x5"), std::string::npos) << message;
    EXPECT_EQ(message.find("channels"), std::string::npos) << message;
  }
}

TEST_F(Formats, MultiPageTiff) {
  const fs::path path = file("pages.tif");
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->supports("multiimage"));
  std::vector<OIIO::ImageSpec> specs(5, OIIO::ImageSpec(7, 5, 1, OIIO::TypeDesc::UINT8));
  ASSERT_TRUE(out->open(path.string(), int(specs.size()), specs.data()));
  for (int page = 0; page < 5; ++page) {
    if (page > 0) {
      ASSERT_TRUE(out->open(path.string(), specs[page], OIIO::ImageOutput::AppendSubimage));
    }
    std::vector<uint8_t> pixels(35, uint8_t(page * 40));
    pixels[0] = uint8_t(page);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  }
  ASSERT_TRUE(out->close());
  const io::LoadedVolume loaded = loadFile(path);
  EXPECT_EQ(loaded.info.format, "TIFF");
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(7, 5, 5));
  for (int page = 0; page < 5; ++page) {
    EXPECT_EQ(loaded.volume.as<uint8_t>()[loaded.volume.index(0, 0, page)], page);
    EXPECT_EQ(loaded.volume.as<uint8_t>()[loaded.volume.index(3, 3, page)], page * 40);
  }
}

TEST_F(Formats, NanAndInfAreCountedAndMadeEmpty) {
  std::vector<float> values(4 * 4 * 4, 2.0f);
  values[5] = std::numeric_limits<float>::quiet_NaN();
  values[9] = -std::numeric_limits<float>::infinity();
  values[10] = 1.0f;
  const fs::path raw = writeBytes("nan.raw", values.data(), values.size() * 4);
  const io::LoadedVolume loaded = load({{"file", raw.string()}, {"dims", {4, 4, 4}}, {"type", "float32"}});
  EXPECT_EQ(loaded.nonFiniteVoxels, 2u);
  EXPECT_EQ(loaded.volume.as<float>()[5], 1.0f);  // the minimum finite value
  EXPECT_EQ(loaded.volume.as<float>()[9], 1.0f);
}

}  // namespace
}  // namespace voltra::test
