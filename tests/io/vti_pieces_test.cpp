// VTK XML image data in pieces, made here: a .vti with several pieces (sharing their
// boundary points, as VTK writes them) and a .pvti naming a .vti per piece. Each point
// must come from its piece; pieces that leave points out are refused.
#include "io_test_support.hpp"

namespace voltra::test {
namespace {

// Point (x, y, z) of a 4 x 3 x 5 image holds x + 10 y + 100 z.
std::string asciiValues(int z0, int z1) {
  std::string text;
  for (int z = z0; z <= z1; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) text += std::to_string(x + 10 * y + 100 * z) + " ";
  return text;
}

std::string piece(int z0, int z1) {
  return "<Piece Extent=\"0 3 0 2 " + std::to_string(z0) + " " + std::to_string(z1) +
         "\"><PointData Scalars=\"v\"><DataArray type=\"Int16\" Name=\"v\" format=\"ascii\">" + asciiValues(z0, z1) +
         "</DataArray></PointData></Piece>";
}

std::string imageData(const std::string& wholeExtent, const std::string& pieces) {
  return "<VTKFile type=\"ImageData\" version=\"1.0\"><ImageData WholeExtent=\"" + wholeExtent +
         "\" Origin=\"1 2 3\" Spacing=\"0.5 0.5 2\">" + pieces + "</ImageData></VTKFile>";
}

class VtiPieces : public ScratchTest {
 protected:
  static void expectImage(const io::LoadedVolume& loaded) {
    const Volume& v = loaded.volume;
    ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 5));
    for (int z = 0; z < 5; ++z)
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) ASSERT_EQ(v.as<int16_t>()[v.index(x, y, z)], x + 10 * y + 100 * z) << x << y << z;
    EXPECT_EQ(v.spacing, glm::dvec3(0.5, 0.5, 2));
    EXPECT_EQ(v.origin, glm::dvec3(0.75, 1.75, 2));  // point 0 at Origin is voxel 0's centre
  }
};

TEST_F(VtiPieces, PiecesOfOneFileAreAssembled) {
  const io::LoadedVolume loaded =
      loadFile(writeText("pieces.vti", imageData("0 3 0 2 0 4", piece(0, 2) + piece(2, 4))));
  EXPECT_NE(loaded.info.format.find("2 pieces"), std::string::npos) << loaded.info.format;
  expectImage(loaded);
  expectFileError(writeText("gap.vti", imageData("0 3 0 2 0 4", piece(0, 1) + piece(3, 4))),
                  {"do not cover the WholeExtent", "12 points missing"});
}

TEST_F(VtiPieces, ParallelFileNamesAFilePerPiece) {
  writeText("part_0.vti", imageData("0 3 0 2 0 2", piece(0, 2)));
  writeText("part_1.vti", imageData("0 3 0 2 2 4", piece(2, 4)));
  const std::string pvti =
      "<VTKFile type=\"PImageData\" version=\"1.0\"><PImageData WholeExtent=\"0 3 0 2 0 4\" GhostLevel=\"0\" "
      "Origin=\"1 2 3\" Spacing=\"0.5 0.5 2\"><PPointData Scalars=\"v\"><PDataArray type=\"Int16\" Name=\"v\"/>"
      "</PPointData><Piece Extent=\"0 3 0 2 0 2\" Source=\"part_0.vti\"/><Piece Extent=\"0 3 0 2 2 4\" "
      "Source=\"part_1.vti\"/></PImageData></VTKFile>";
  const io::LoadedVolume loaded = loadFile(writeText("whole.pvti", pvti));
  EXPECT_EQ(loaded.info.format, "VTK XML parallel image data (2 pieces)");
  EXPECT_EQ(loaded.info.files, 3u);
  expectImage(loaded);
  fs::remove(file("part_1.vti"));
  expectFileError(file("whole.pvti"), {"part_1.vti", "does not exist"});
  writeText("part_1.vti", imageData("0 3 0 2 2 3", piece(2, 3)));  // the last slice, z = 4, missing
  expectFileError(file("whole.pvti"), {"do not cover the WholeExtent", "12 points missing"});
}

}  // namespace
}  // namespace voltra::test
