// Legacy VTK structured points read by voltra's own reader: header lines holding only
// whitespace (which VTK skips and ITK refuses), CRLF line ends, ASCII and big-endian BINARY
// data, the array it picks, and refusals that name the line and what was expected.
#include <cstring>

#include "io_test_support.hpp"

namespace voltra::test {
namespace {

class VtkLegacy : public ScratchTest {
 protected:
  // A binary file: `header` then the big-endian int16 values 0, 7, 14, ... and a newline.
  fs::path binaryFile(const std::string& name, const std::string& header, int count) {
    std::string bytes = header;
    for (int i = 0; i < count; ++i) {
      const int16_t v = int16_t(7 * i - 20);
      bytes += char((uint16_t(v) >> 8) & 0xff);
      bytes += char(uint16_t(v) & 0xff);
    }
    bytes += "\n";
    return writeText(name, bytes);
  }
};

TEST_F(VtkLegacy, WhitespaceOnlyHeaderLinesAreSkipped) {
  // Blank lines of spaces and tabs, and CRLF line ends, between every header line.
  const std::string header =
      "# vtk DataFile Version 3.0\r\n   \r\n \t \r\nBINARY\r\n  \r\nDATASET STRUCTURED_POINTS\r\n\t\r\n"
      "DIMENSIONS 4 3 2\r\n    \r\nSPACING 0.5 1 2\r\nORIGIN 10 20 30\r\n  \r\nPOINT_DATA 24\r\n \r\n"
      "SCALARS density short 1\r\n\t \r\nLOOKUP_TABLE default\r\n";
  const io::LoadedVolume loaded = loadFile(binaryFile("spaces.vtk", header, 24));
  EXPECT_EQ(loaded.info.format, "VTK legacy (binary)");
  EXPECT_EQ(loaded.info.fileType, "int16");
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(4, 3, 2));
  for (int i = 0; i < 24; ++i) ASSERT_EQ(loaded.volume.as<int16_t>()[i], 7 * i - 20) << i;
  EXPECT_EQ(loaded.volume.spacing, glm::dvec3(0.5, 1, 2));
  // ORIGIN is point 0, the centre of voxel 0; voltra's origin is its corner.
  EXPECT_EQ(loaded.volume.origin, glm::dvec3(10 - 0.25, 20 - 0.5, 30 - 1));
}

TEST_F(VtkLegacy, SharedDatasetWithWhitespaceLinesReadsAsTheOriginal) {
  std::vector<char> bytes = readBytes(dataPath("ironProt.vtk"));
  std::string text(bytes.begin(), bytes.end());
  // Every empty header line of ironProt.vtk (lines 3, 5 and 10) gets spaces and a tab.
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    at = text.find("\n\n", at);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + 1, "  \t ");
    at += 2;
  }
  const io::LoadedVolume original = loadFile(dataPath("ironProt.vtk"));
  const io::LoadedVolume spaced = loadFile(writeText("iron.vtk", text));
  ASSERT_EQ(spaced.volume.dims(), original.volume.dims());
  EXPECT_EQ(std::memcmp(spaced.volume.bytes().data(), original.volume.bytes().data(), original.volume.bytes().size()),
            0);
}

TEST_F(VtkLegacy, AsciiWithABlankTitleAndValuesAcrossLines) {
  const fs::path file = writeText("ascii.vtk",
                                  "# vtk DataFile Version 2.0\n\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 1\n"
                                  "ASPECT_RATIO 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 6\nSCALARS v float\n"
                                  "LOOKUP_TABLE default\n0.5 1.5\n  2.5\n3.5 4.5 5.5\n");
  const io::LoadedVolume loaded = loadFile(file);
  EXPECT_EQ(loaded.info.format, "VTK legacy (ASCII)");
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(loaded.volume.as<float>()[i], 0.5f + float(i));
}

TEST_F(VtkLegacy, DirectionRotatesTheAxesAboutTheFirstPoint) {
  // The x axis along world y, the y axis along world -x: DIRECTION's rows are the matrix's.
  const fs::path file = writeText("oblique.vtk",
                                  "# vtk DataFile Version 5.1\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                                  "DIMENSIONS 2 2 1\nSPACING 2 4 1\nORIGIN 10 20 30\nDIRECTION 0 -1 0 1 0 0 0 0 1\n"
                                  "POINT_DATA 4\nSCALARS v short\nLOOKUP_TABLE default\n1 2 3 4\n");
  const Volume& v = loadFile(file).volume;
  EXPECT_EQ(v.direction[0], glm::dvec3(0, 1, 0));
  EXPECT_EQ(v.direction[1], glm::dvec3(-1, 0, 0));
  const glm::dvec3 centre0 = v.origin + v.indexToWorld() * glm::dvec3(0.5);
  EXPECT_NEAR(glm::length(centre0 - glm::dvec3(10, 20, 30)), 0.0, 1e-12);  // point 0 stays at ORIGIN
  const glm::dvec3 centre1 = v.origin + v.indexToWorld() * glm::dvec3(1.5, 0.5, 0.5);
  EXPECT_NEAR(glm::length(centre1 - glm::dvec3(10, 22, 30)), 0.0, 1e-12);  // one x step: +2 in world y
}

TEST_F(VtkLegacy, ScalarsArePickedOverEarlierAttributesWhichAreSkipped) {
  // VECTORS (skipped, 3 x 4 floats) and a FIELD come before the SCALARS it reads.
  std::string header =
      "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\nPOINT_DATA 4\n"
      "VECTORS flow float\n";
  header += std::string(4 * 3 * 4, '\x7f');
  header += "\nFIELD extra 1\nweights 1 4 unsigned_char\n";
  header += std::string(4, '\x01');
  header += "\nSCALARS s short\nLOOKUP_TABLE default\n";
  const io::LoadedVolume loaded = loadFile(binaryFile("picked.vtk", header, 4));
  EXPECT_EQ(loaded.info.notes.front(), "SCALARS \"s\"");
  for (int i = 0; i < 4; ++i) EXPECT_EQ(loaded.volume.as<int16_t>()[i], 7 * i - 20);
  // Without SCALARS the first point attribute is read: three components to choose from.
  const fs::path vectors = writeText("vectors.vtk",
                                     "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n"
                                     "DIMENSIONS 2 1 1\nPOINT_DATA 2\nVECTORS v double\n1 2 3 4 5 6\n");
  expectFileError(vectors, {"3 components per voxel", "volume.component"});
  const io::LoadedVolume second = load({{"file", vectors.string()}, {"component", 1}});
  EXPECT_EQ(second.volume.as<float>()[0], 2.0f);
  EXPECT_EQ(second.volume.as<float>()[1], 5.0f);
}

TEST_F(VtkLegacy, RefusalsNameTheLineAndWhatWasExpected) {
  const std::string good =
      "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\nPOINT_DATA 2\n"
      "SCALARS s int\nLOOKUP_TABLE default\n1 2\n";
  ASSERT_EQ(loadFile(writeText("good.vtk", good)).volume.voxelCount(), 2u);
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return writeText("bad.vtk", text);
  };
  expectFileError(variant("# vtk DataFile", "# VTX DataFile"), {"line 1", "# vtk DataFile Version"});
  expectFileError(variant("ASCII", "TEXT"), {"line 3", "expected ASCII or BINARY", "TEXT"});
  expectFileError(variant("STRUCTURED_POINTS", "POLYDATA"), {"line 4", "DATASET POLYDATA is not supported"});
  expectFileError(variant("DIMENSIONS 2 1 1", "DIMENSION 2 1 1"), {"line 5", "expected DIMENSIONS", "DIMENSION"});
  expectFileError(variant("DIMENSIONS 2 1 1", "DIMENSIONS 2 x 1"), {"line 5", "a whole number of points", "x"});
  expectFileError(variant("POINT_DATA 2", "POINT_DATA 3"), {"line 6", "POINT_DATA 3", "DIMENSIONS 2 1 1"});
  expectFileError(variant("SCALARS s int", "SCALARS s complex"), {"line 7", "unknown data type", "complex"});
  expectFileError(variant("SCALARS s int", "SCALARS s long"), {"line 7", "long", "is not supported"});
  expectFileError(variant("1 2\n", "1 two\n"), {"line 9", "\"two\", not a number"});
  expectFileError(variant("1 2\n", "1\n"), {"the file ends after 1 of the 2 values"});
  // Lines of whitespace count: the refusal names the line of the file.
  expectFileError(variant("ASCII\n", "\n \nTEXT\n"), {"line 5", "expected ASCII or BINARY"});
}

TEST_F(VtkLegacy, BinaryNeedsItsLookupTableLineAndAllItsBytes) {
  const std::string header =
      "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 1 1\nPOINT_DATA 4\n"
      "SCALARS s short\n";
  expectFileError(binaryFile("nolut.vtk", header, 4), {"line 8", "LOOKUP_TABLE"});
  expectFileError(binaryFile("short.vtk", header + "LOOKUP_TABLE default\n", 3),
                  {"bytes of voxels after its header", "need 8"});
}

}  // namespace
}  // namespace voltra::test
