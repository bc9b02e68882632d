// Broken input made from the real datasets: truncated, header edited, bytes flipped. Each
// is refused with one line naming the file and the problem, never a crash or a volume
// half-filled with garbage.
#include <algorithm>

#include "io_test_support.hpp"

namespace voltra::test {
namespace {

using nlohmann::json;

class Corrupt : public ScratchTest {
 protected:
  // A copy of a dataset with its bytes changed by `edit`.
  fs::path variant(const std::string& dataset, const std::string& name,
                   const std::function<void(std::vector<char>&)>& edit) {
    std::vector<char> bytes = readBytes(dataPath(dataset));
    edit(bytes);
    return writeBytes(name, bytes);
  }
  static std::function<void(std::vector<char>&)> truncate(double fraction) {
    return [fraction](std::vector<char>& b) { b.resize(std::size_t(double(b.size()) * fraction)); };
  }
  static std::function<void(std::vector<char>&)> flip(std::size_t from, std::size_t count) {
    return [from, count](std::vector<char>& b) {
      for (std::size_t i = from; i < std::min(b.size(), from + count); ++i) b[i] = char(b[i] ^ 0x5a);
    };
  }
  static std::function<void(std::vector<char>&)> replace(const std::string& from, const std::string& to) {
    return [from, to](std::vector<char>& b) {
      std::string text(b.begin(), b.end());
      const auto at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
      b.assign(text.begin(), text.end());
    };
  }
};

TEST_F(Corrupt, GzipNrrd) {
  expectFileError(variant("FLAIR.nrrd", "cut.nrrd", truncate(0.5)), {"truncated"});
  expectFileError(variant("FLAIR.nrrd", "flipped.nrrd", flip(600000, 64)), {"corrupt compressed data"});
  expectFileError(variant("FLAIR.nrrd", "bigger.nrrd", replace("sizes: 124 160 140", "sizes: 124 160 150")),
                  {"need 2976000"});
  expectFileError(variant("FLAIR.nrrd", "zero.nrrd", replace("sizes: 124 160 140", "sizes: 124 0 140")), {"zero"});
  expectFileError(variant("FLAIR.nrrd", "type.nrrd", replace("type: unsigned char", "type: unsigned quux")), {"type"});
  expectFileError(variant("FLAIR.nrrd", "huge.nrrd", replace("sizes: 124 160 140", "sizes: 9000000 9000000 9000000")),
                  {"too large"});
}

TEST_F(Corrupt, DetachedRawNrrd) {
  fs::copy_file(dataPath("nucleon/nucleon.nrrd"), file("nucleon.nrrd"));
  std::vector<char> raw = readBytes(dataPath("nucleon/nucleon.raw"));
  raw.resize(60000);
  writeBytes("nucleon.raw", raw);
  expectFileError(file("nucleon.nrrd"), {"60000", "68921"});
  fs::remove(file("nucleon.raw"));
  expectFileError(file("nucleon.nrrd"), {"nucleon"});
}

TEST_F(Corrupt, MetaImage) {
  expectFileError(variant("mha.mha", "cut.mha", truncate(0.6)), {"truncated"});
  expectFileError(variant("mha.mha", "flipped.mha", flip(3000, 64)), {"corrupt compressed data"});
  // The header claims one slice more than the compressed data holds.
  fs::copy_file(dataPath("frog/frogtissue.zraw"), file("frogtissue.zraw"));
  const fs::path more =
      variant("frog/frogtissue.mhd", "more.mhd", replace("DimSize = 500 470 136", "DimSize = 500 470 137"));
  expectLoadError({{"file", more.string()}}, {"frogtissue.zraw", "ends after 31960000 bytes", "needs 32195000"});
  const fs::path overflow = variant("frog/frogtissue.mhd", "overflow.mhd",
                                    replace("DimSize = 500 470 136", "DimSize = 2000000000 2000000000 2000000000"));
  expectFileError(overflow, {"overflows 64 bits"});
  const fs::path memory =
      variant("frog/frogtissue.mhd", "memory.mhd", replace("DimSize = 500 470 136", "DimSize = 100000 100000 1000"));
  expectFileError(memory, {"of memory, more than the"});
  const fs::path type = variant("frog/frogtissue.mhd", "type.mhd", replace("MET_UCHAR", "MET_QUUX"));
  expectFileError(type, {"voxel type"});
  std::vector<char> zraw = readBytes(file("frogtissue.zraw"));
  zraw.resize(zraw.size() / 2);
  writeBytes("frogtissue.zraw", zraw);
  expectLoadError({{"file", file("more.mhd").string()}}, {"frogtissue.zraw", "truncated"});
}

TEST_F(Corrupt, Nifti) {
  expectFileError(variant("shear.nii.gz", "cut.nii.gz", truncate(0.5)), {"truncated"});
  // Flipped bytes late in the stream: only the gzip checksum can tell.
  expectFileError(variant("shear.nii.gz", "flipped.nii.gz", flip(1200000, 8)), {"corrupt compressed data"});
  expectFileError(variant("shear.nii.gz", "magic.nii.gz", flip(0, 4)), {"NIfTI"});
}

TEST_F(Corrupt, LegacyVtk) {
  expectFileError(variant("ironProt.vtk", "cut.vtk", truncate(0.7)), {"truncated"});
  expectFileError(variant("ironProt.vtk", "bigger.vtk", replace("DIMENSIONS 68 68 68", "DIMENSIONS 68 68 69")),
                  {"DIMENSIONS"});
}

TEST_F(Corrupt, VtkXml) {
  expectFileError(variant("hydrogen.vti", "cut.vti", truncate(0.5)), {"XML"});
  expectFileError(variant("hydrogen.vti", "extent.vti",
                          replace("WholeExtent=\"0 63 0 63 0 63\"", "WholeExtent=\"0 63 0 63 0 64\"")),
                  {"extent"});
  // A flipped character inside the compressed blocks: zlib's checksum refuses it.
  expectFileError(variant("hydrogen.vti", "flipped.vti",
                          [](std::vector<char>& b) {
                            std::string text(b.begin(), b.end());
                            // Past the block header's base64 (35 UInt32 = 188 characters), inside block 0.
                            const auto at = text.find('>', text.find("format=\"binary\"")) + 400;
                            b[at] = b[at] == 'Q' ? 'R' : 'Q';
                          }),
                  {"compressed"});
}

TEST_F(Corrupt, VtkJsAndFreeSurferAndVoreen) {
  const fs::path folder = file("lidc.vti");
  fs::create_directories(folder / "data");
  const std::string id = "b1ad142a1ebc80f957fcdc329e876d51";
  std::vector<char> gz = readBytes(dataPath("LIDC2.vti/data/" + id + ".gz"));
  gz.resize(gz.size() / 3);
  writeBytes("lidc.vti/data/" + id + ".gz", gz);
  fs::copy_file(dataPath("LIDC2.vti/index.json"), folder / "index.json");
  expectLoadError({{"file", folder.string()}}, {id, "truncated"});
  std::vector<char> index = readBytes(dataPath("LIDC2.vti/index.json"));
  std::string text(index.begin(), index.end());
  text.replace(text.find("\"size\": 8716288"), 15, "\"size\": 8716287");
  writeText("lidc.vti/index.json", text);
  expectLoadError({{"file", folder.string()}}, {"index.json", "8716287"});

  expectFileError(variant("brainmask.mgz", "cut.mgz", truncate(0.4)), {"truncated"});
  expectFileError(variant("brainmask.mgz", "flipped.mgz", flip(900000, 16)), {"corrupt compressed data"});

  fs::copy_file(dataPath("walnut/walnut.vvd"), file("walnut.vvd"));
  std::vector<char> raw = readBytes(dataPath("walnut/walnut.raw"));
  raw.resize(raw.size() - 2);
  writeBytes("walnut.raw", raw);
  expectLoadError({{"file", file("walnut.vvd").string()}}, {"walnut.raw", "needs 2801664"});
  expectFileError(variant("walnut/walnut.vvd", "bad.vvd", replace("format=\"uint16\"", "format=\"uint12\"")),
                  {"uint12"});
}

TEST_F(Corrupt, EnhancedDicom) { expectFileError(variant("enh.dcm", "cut.dcm", truncate(0.8)), {"cut.dcm"}); }

TEST_F(Corrupt, PathsAndRawDimensions) {
  expectFileError(file("missing.nrrd"), {"does not exist"});
  fs::create_directories(file("folder.nrrd"));
  expectFileError(file("folder.nrrd"), {"is a directory"});
  const fs::path raw = writeBytes("x.raw", std::vector<char>(100, 0));
  expectFileError(raw, {"headerless raw", "volume.dims"});
  expectLoadError({{"file", raw.string()}, {"dims", {1048576, 1048576, 1048576}}, {"type", "float64"}},
                  {"x.raw", "memory"});
  expectLoadError({{"file", raw.string()}, {"dims", {10, 10, 2}}, {"type", "uint8"}},
                  {"x.raw", "has 100 bytes", "needs 200"});
  expectLoadError({{"file", raw.string()}, {"dims", {5, 5, 4}}, {"type", "uint8"}, {"header_bytes", 1}},
                  {"x.raw", "needs 101"});
  writeText("x.raw.json", R"({"dims": [2147483647, 2147483647, 2147483647], "type": "float64"})");
  expectFileError(raw, {"overflows 64 bits"});
  expectLoadError({{"file", file("folder.nrrd").string()}, {"dims", {2, 2, 2}}, {"type", "uint8"}}, {"is a directory"});
  expectLoadError({{"file", dataPath("FLAIR.nrrd")}, {"endianness", "big"}}, {"volume.endianness", "only for raw"});
  expectLoadError({{"file", dataPath("FLAIR.nrrd")}, {"component", 1}},
                  {"FLAIR.nrrd", "volume.component 1 is out of range"});
  const fs::path unknown = writeText("data.xyz", "hello");
  expectFileError(unknown, {"unknown format"});
}

}  // namespace
}  // namespace voltra::test
