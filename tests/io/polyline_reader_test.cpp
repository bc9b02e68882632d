// Line files: CSV rows line_id,x,y,z and legacy VTK POLYDATA (classic cells and 5.1's
// offsets, ASCII and BINARY, a blank title), each against the points the test wrote; broken
// files name the line at fault.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "io/polyline_reader.hpp"

namespace voltra::io {
namespace {

std::string errorOf(auto&& parse) {
  try {
    parse();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

void expectPoints(const Polyline& line, const std::vector<glm::dvec3>& points) {
  ASSERT_EQ(line.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(line.points[i], points[i]) << "point " << i;
}

TEST(PolylineFiles, CsvGroupsRowsByIdInTheOrderIdsAppear) {
  const std::string text =
      "line_id,x,y,z\n"
      "# a comment\n"
      "7, 0, 0, 0\n"
      "3,1.5,2,-3e2\n"
      "\n"
      "7,1,0,0\r\n"
      "3,4,5,6\n"
      "7,2,0,0.25\n";
  const std::vector<Polyline> lines = parsePolylinesCsv(text, "f");
  ASSERT_EQ(lines.size(), 2u);
  expectPoints(lines[0], {{0, 0, 0}, {1, 0, 0}, {2, 0, 0.25}});
  expectPoints(lines[1], {{1.5, 2, -300}, {4, 5, 6}});
  // No header: the first row is a row.
  expectPoints(parsePolylinesCsv("a,1,2,3\na,4,5,6", "f").at(0), {{1, 2, 3}, {4, 5, 6}});
}

TEST(PolylineFiles, CsvErrorsNameTheLine) {
  EXPECT_NE(errorOf([] { parsePolylinesCsv("line_id,x,y,z\n1,0,0,0\n1,0,0\n", "f"); }).find("f: line 3: expected 4"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parsePolylinesCsv("1,0,0,0\n\n1,0,zero,0\n", "f"); }).find("line 3: y is not a finite"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parsePolylinesCsv("1,0,0,inf\n", "f"); }).find("line 1: z"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePolylinesCsv(",0,0,0\n", "f"); }).find("line_id is empty"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePolylinesCsv("line_id,x,y,z\n# nothing\n", "f"); }).find("holds no rows"),
            std::string::npos);
}

const std::vector<glm::dvec3> kPoints = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0.5, 0.5, 3.25}, {-1, -2, -3}};

std::string asciiPoints() { return "POINTS 5 float\n0 0 0 1 0 0\n1 2 0 0.5 0.5 3.25\n-1 -2 -3\n"; }

TEST(PolylineFiles, VtkAsciiClassicCellsWithABlankTitle) {
  const std::string text = "# vtk DataFile Version 3.0\n   \nASCII\n\nDATASET POLYDATA\n" + asciiPoints() +
                           "VERTICES 1 2\n1 4\nLINES 2 7\n3 0 1 2\n2 3 4\nPOINT_DATA 5\nSCALARS s float\n";
  const std::vector<Polyline> lines = parsePolylinesVtk(text, "f");
  ASSERT_EQ(lines.size(), 2u);
  expectPoints(lines[0], {kPoints[0], kPoints[1], kPoints[2]});
  expectPoints(lines[1], {kPoints[3], kPoints[4]});
}

TEST(PolylineFiles, VtkAsciiOffsetsAndConnectivity) {
  const std::string text = "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n" + asciiPoints() +
                           "LINES 3 5\nOFFSETS vtktypeint64\n0 2 5\nCONNECTIVITY vtktypeint64\n4 0 1 2 3\n";
  const std::vector<Polyline> lines = parsePolylinesVtk(text, "f");
  ASSERT_EQ(lines.size(), 2u);
  expectPoints(lines[0], {kPoints[4], kPoints[0]});
  expectPoints(lines[1], {kPoints[1], kPoints[2], kPoints[3]});
}

template <typename T>
void appendBigEndian(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (std::endian::native == std::endian::little) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

TEST(PolylineFiles, VtkBinaryBigEndian) {
  std::string text = "# vtk DataFile Version 3.0\ntitle\nBINARY\nDATASET POLYDATA\nPOINTS 5 double\n";
  for (const glm::dvec3& p : kPoints) {
    for (int a = 0; a < 3; ++a) appendBigEndian(text, p[a]);
  }
  text += "\nLINES 1 4\n";
  for (int32_t v : {3, 4, 2, 0}) appendBigEndian(text, v);
  text += "\nLINES 2 5\nOFFSETS vtktypeint64\n";
  for (int64_t v : {0, 2}) appendBigEndian(text, v);
  text += "\nCONNECTIVITY vtktypeint32\n";
  for (int32_t v : {1, 3, 9}) appendBigEndian(text, v);  // 5 claimed, 3 present: the cells read only [0, 2)
  text += "\n";
  const std::string shortError = errorOf([&] { parsePolylinesVtk(text, "f"); });
  EXPECT_NE(shortError.find("CONNECTIVITY: the file ends early"), std::string::npos) << shortError;
  text.resize(text.rfind("CONNECTIVITY"));
  text += "CONNECTIVITY vtktypeint32\n";
  for (int32_t v : {1, 3, 9, 9, 9}) appendBigEndian(text, v);
  const std::vector<Polyline> lines = parsePolylinesVtk(text, "f");
  ASSERT_EQ(lines.size(), 2u);
  expectPoints(lines[0], {kPoints[4], kPoints[2], kPoints[0]});
  expectPoints(lines[1], {kPoints[1], kPoints[3]});
}

TEST(PolylineFiles, VtkErrorsNameTheLine) {
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";
  auto error = [](const std::string& text) { return errorOf([&] { parsePolylinesVtk(text, "f"); }); };
  EXPECT_NE(error(head + asciiPoints() + "LINES 1 3\n2 0 5\n").find("line 10: LINES: cell 0 names point 5"),
            std::string::npos)
      << error(head + asciiPoints() + "LINES 1 3\n2 0 5\n");
  EXPECT_NE(error(head + asciiPoints() + "LINES 1 3\n2 0 x\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error(head + asciiPoints() + "LINES 1 3\n4 0 1\n").find("cell 0 claims 4 points"), std::string::npos);
  EXPECT_NE(error(head + "LINES 1 3\n2 0 1\n").find("LINES come before POINTS"), std::string::npos);
  EXPECT_NE(error(head + asciiPoints() + "CELLS 1 2\n").find("line 9: unexpected 'CELLS'"), std::string::npos);
  EXPECT_NE(error(head + asciiPoints()).find("holds no LINES"), std::string::npos);
  EXPECT_NE(error(head + "POINTS 2 float\n0 0 0 1 1\n").find("ends after 5 of 6 values"), std::string::npos);
  EXPECT_NE(error(head + "POINTS 99999999999 float\n0 0 0\n").find("do not fit the file"), std::string::npos);
  EXPECT_NE(error("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n").find("not POLYDATA"),
            std::string::npos);
  EXPECT_NE(error("hello\n").find("line 1: expected '# vtk DataFile Version"), std::string::npos);
  EXPECT_NE(error("# vtk DataFile Version 3.0\nt\nTEXT\n").find("expected ASCII or BINARY"), std::string::npos);
}

TEST(PolylineFiles, FilesDispatchByExtensionAndSceneLinesLoad) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "voltra_polyline_files";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.csv") << "1,0,0,0\n1,1,1,1\n";
  std::ofstream(dir / "b.vtk") << "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                               << asciiPoints() << "LINES 1 3\n2 0 4\n";
  std::ofstream(dir / "c.json") << R"({"polylines": [{"points": [[0, 0, 0], [1, 1, 1]]}]})";
  std::ofstream(dir / "broken.json") << "{\"polylines\": [\n  {\"points\": [[0, 0, 0],\n  ]}]}";
  std::ofstream(dir / "wrong.json") << R"({"polylines": [{"points": [[0, 0, 0]]}, {"points": [[0, 0]]}]})";
  std::ofstream(dir / "d.txt") << "1,0,0,0\n";
  expectPoints(readPolylines(dir / "a.csv").at(0), {{0, 0, 0}, {1, 1, 1}});
  expectPoints(readPolylines(dir / "b.vtk").at(0), {kPoints[0], kPoints[4]});
  expectPoints(readPolylines(dir / "c.json").at(0), {{0, 0, 0}, {1, 1, 1}});
  EXPECT_NE(errorOf([&] { readPolylines(dir / "broken.json"); }).find("line 3"), std::string::npos);
  EXPECT_NE(errorOf([&] { readPolylines(dir / "wrong.json"); }).find("polylines[1].points[0]"), std::string::npos);
  EXPECT_NE(errorOf([&] { readPolylines(dir / "d.txt"); }).find("unknown line format '.txt'"), std::string::npos);
  EXPECT_NE(errorOf([&] { readPolylines(dir / "missing.csv"); }).find("does not exist"), std::string::npos);
  Scene scene;
  scene.lines.file = dir / "b.vtk";
  loadSceneLines(scene);
  EXPECT_EQ(scene.lines.segmentCount(), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace voltra::io
