// VTK SLC files made here (../shared/data has none): a header, an RGB icon and slices,
// raw and run-length encoded, read back voxel for voxel; broken runs and short files refused.
#include "io_test_support.hpp"

namespace voltra::test {
namespace {

constexpr int kX = 5, kY = 4, kZ = 3;

int value(int x, int y, int z) { return y < 2 ? 40 * z : (x * 31 + y * 7 + z * 3) % 256; }

// Runs of one slice: rows 0 and 1 are constant (repeat runs, one longer than a row), rows 2
// and 3 vary (one literal run), then the end marker.
std::string encodeSlice(int z) {
  std::string runs;
  runs += char(2 * kX);  // repeat: length 10, no high bit
  runs += char(value(0, 0, z));
  runs += char(0x80 | (2 * kX));  // literal: 10 bytes follow
  for (int y = 2; y < kY; ++y)
    for (int x = 0; x < kX; ++x) runs += char(value(x, y, z));
  runs += '\0';
  return runs;
}

std::string slcFile(int compression, const std::string& firstSlice = "") {
  std::string text = "11111\n5 4 3\n8\n0.5 0.25 2\n1\n0\n0\n" + std::to_string(compression) + "\n2 2 X";
  text += std::string(3 * 2 * 2, '\x55');  // the icon's red, green and blue planes
  for (int z = 0; z < kZ; ++z) {
    if (compression == 0) {
      for (int y = 0; y < kY; ++y)
        for (int x = 0; x < kX; ++x) text += char(value(x, y, z));
    } else {
      const std::string runs = z == 0 && !firstSlice.empty() ? firstSlice : encodeSlice(z);
      text += std::to_string(runs.size()) + " X" + runs;
    }
  }
  return text;
}

class Slc : public ScratchTest {
 protected:
  void expectVoxels(const io::LoadedVolume& loaded) {
    ASSERT_EQ(loaded.volume.dims(), glm::ivec3(kX, kY, kZ));
    for (int z = 0; z < kZ; ++z)
      for (int y = 0; y < kY; ++y)
        for (int x = 0; x < kX; ++x)
          ASSERT_EQ(loaded.volume.as<uint8_t>()[loaded.volume.index(x, y, z)], value(x, y, z)) << x << y << z;
    EXPECT_EQ(loaded.volume.spacing, glm::dvec3(0.5, 0.25, 2));
    EXPECT_EQ(loaded.volume.origin, glm::dvec3(-0.25, -0.125, -1));  // point 0 at the origin
  }
};

TEST_F(Slc, RunLengthEncodedSlices) {
  const io::LoadedVolume loaded = loadFile(writeText("rle.slc", slcFile(1)));
  EXPECT_EQ(loaded.info.format, "VTK SLC (run-length)");
  EXPECT_EQ(loaded.info.fileType, "uint8");
  expectVoxels(loaded);
}

TEST_F(Slc, RawSlicesAndDetectionByTheMagicNumber) {
  expectVoxels(loadFile(writeText("raw.slc", slcFile(0))));
  expectVoxels(loadFile(writeText("noname.vol", slcFile(0))));  // no telling extension
}

TEST_F(Slc, BrokenFilesAreRefusedNamingThePart) {
  std::string tooLong = encodeSlice(0);
  tooLong.insert(tooLong.size() - 1, std::string{char(3), char(9)});  // 3 more voxels than the slice has
  expectFileError(writeText("long.slc", slcFile(1, tooLong)), {"slice 0", "more than the slice's 20 bytes"});
  std::string tooShort = encodeSlice(0);
  tooShort.erase(0, 2);  // the first run gone: 10 voxels missing
  expectFileError(writeText("short.slc", slcFile(1, tooShort)), {"slice 0", "10 of the slice's 20 bytes"});
  std::string cut = slcFile(0);
  cut.resize(cut.size() - 7);
  expectFileError(writeText("cut.slc", cut), {"slice 2", "truncated"});
  std::string bits = slcFile(0);
  bits.replace(bits.find("\n8\n"), 3, "\n16\n");
  expectFileError(writeText("bits.slc", bits), {"16 bits per voxel"});
  std::string compression = slcFile(0);
  compression.replace(compression.find("\n0\n2 2 X"), 3, "\n7\n");
  expectFileError(writeText("compression.slc", compression), {"compression 7"});
  std::string dims = slcFile(0);
  dims.replace(dims.find("5 4 3"), 5, "5 -4 3");
  expectFileError(writeText("dims.slc", dims), {"y size", "-4"});
}

}  // namespace
}  // namespace voltra::test
