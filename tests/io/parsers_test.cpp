// The parsers voltra writes itself (also the fuzz targets' subjects, fuzz/): small exact
// cases and the errors for malformed input.
#include <cstring>

#include "io/base64.hpp"
#include "io/mgh_reader.hpp"
#include "io/nifti_header.hpp"
#include "io/nrrd_check.hpp"
#include "io/raw_sidecar.hpp"
#include "io/sample_type.hpp"
#include "io/vti_reader.hpp"
#include "io/vtkjs_reader.hpp"
#include "io/vvd_reader.hpp"
#include "io_test_support.hpp"

namespace voltra::test {
namespace {

std::string text(const std::vector<std::byte>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

TEST(Base64, DecodesRunsWithPaddingInTheMiddle) {
  EXPECT_EQ(text(io::decodeBase64("aGVsbG8=")), "hello");
  EXPECT_EQ(text(io::decodeBase64("aGk=aGk=")), "hihi");  // two runs, as VTK writes header and data
  EXPECT_EQ(text(io::decodeBase64(" aG\nVs bG8= ")), "hello");
  EXPECT_THROW(io::decodeBase64("aGV"), Error);
  EXPECT_THROW(io::decodeBase64("a*Vs"), Error);
  EXPECT_THROW(io::decodeBase64("=abc"), Error);
}

TEST(NrrdCheck, FindsTheGzipStream) {
  const std::string attached = "NRRD0004\ntype: uchar\nencoding: gzip\nsizes: 2 2 2\n\nDATA";
  const io::NrrdStreamLocation a = io::parseNrrdStreamLocation(attached);
  EXPECT_TRUE(a.gzip);
  EXPECT_TRUE(a.checkable);
  EXPECT_EQ(a.offset, attached.find("DATA"));
  const io::NrrdStreamLocation detached =
      io::parseNrrdStreamLocation("NRRD0001\nencoding: gz\ndatafile: ./x.raw.gz\n\n");
  EXPECT_EQ(detached.dataFile, "./x.raw.gz");
  EXPECT_FALSE(io::parseNrrdStreamLocation("NRRD0004\nencoding: gzip\nbyte skip: 10\n\n").checkable);
  EXPECT_FALSE(io::parseNrrdStreamLocation("NRRD0004\nencoding: raw\n\n").gzip);
  EXPECT_THROW(io::parseNrrdStreamLocation("PNG"), Error);
}

TEST(RawSidecar, ParsesEveryKey) {
  const io::RawVolumeInfo info = io::parseRawSidecar(
      R"({"dims": [3, 4, 5], "type": "float64", "spacing": [1, 2, 3], "origin": [4, 5, 6],
          "direction": [[0, 1, 0], [1, 0, 0], [0, 0, -1]], "endianness": "big", "header_bytes": 12, "components": 2,
          "modality": "MR"})",
      "a.raw.json", "a.raw");
  EXPECT_EQ(info.dims, (std::array<std::int64_t, 3>{3, 4, 5}));
  EXPECT_EQ(info.type, io::SampleType::kFloat64);
  EXPECT_TRUE(info.bigEndian);
  EXPECT_EQ(info.headerBytes, 12u);
  EXPECT_EQ(info.components, 2);
  EXPECT_EQ(info.direction[0], glm::dvec3(0, 1, 0));
  EXPECT_EQ(info.modality, "MR");
  for (const char* bad :
       {R"({"dims": [0, 4, 5], "type": "uint8"})", R"({"dims": [3, 4, 5], "type": "uint8", "spacing": [1, 0, 1]})",
        R"({"dims": [3, 4, 5], "type": "uint8", "direction": [[1, 0, 0], [1, 0, 0], [0, 0, 1]]})",
        R"({"dims": [3, 4, 5], "type": "uint8", "endianness": "middle"})", R"([1, 2])", R"({"type": "uint8"})"}) {
    EXPECT_THROW(io::parseRawSidecar(bad, "a.raw.json", "a.raw"), Error) << bad;
  }
}

TEST(NiftiHeader, RefusesWhatIsNotNifti) {
  std::vector<std::byte> bytes(348);
  EXPECT_THROW(io::parseNiftiHeader(bytes), Error);  // sizeof_hdr 0
  const int32_t size = 348;
  std::memcpy(bytes.data(), &size, 4);
  EXPECT_THROW(io::parseNiftiHeader(bytes), Error);  // no magic
  std::memcpy(bytes.data() + 344, "n+1", 4);
  EXPECT_THROW(io::parseNiftiHeader(bytes), Error);  // dim[0] = 0
  const int16_t dims[4] = {3, 2, 2, 2};
  std::memcpy(bytes.data() + 40, dims, sizeof(dims));
  const io::NiftiHeader header = io::parseNiftiHeader(bytes);
  EXPECT_EQ(header.dim[3], 2);
  EXPECT_EQ(header.dim[4], 1);                   // unused dimensions count as 1
  EXPECT_THROW(io::niftiSample(header), Error);  // datatype 0
}

TEST(VtiDocument, ParsesTheImageAndRefusesOtherData) {
  const std::string doc =
      R"(<?xml version="1.0"?><VTKFile type="ImageData" byte_order="LittleEndian" header_type="UInt32">
    <ImageData WholeExtent="0 1 0 0 0 0" Origin="1 2 3" Spacing="0.5 0.5 2" Direction="0 1 0 1 0 0 0 0 1">
    <Piece Extent="0 1 0 0 0 0"><PointData Scalars="s"><DataArray type="UInt8" Name="s" format="ascii">7 9</DataArray>
    </PointData></Piece></ImageData></VTKFile>)";
  const io::VtiDocument d = io::parseVti(doc);
  EXPECT_EQ(d.dims(), (std::array<std::int64_t, 3>{2, 1, 1}));
  EXPECT_EQ(d.direction[0], glm::dvec3(0, 1, 0));  // rows of the attribute are world axes: column 0 is (m00, m10, m20)
  const std::vector<std::byte> values = io::vtiArrayBytes(d, 2);
  EXPECT_EQ(std::to_integer<int>(values[1]), 9);
  std::string rectilinear = doc;
  rectilinear.replace(rectilinear.find("type=\"ImageData\""), 16, "type=\"RectilinearGrid\"");
  EXPECT_THROW(io::parseVti(rectilinear), Error);
  EXPECT_THROW(io::vtiArrayBytes(d, 3), Error);  // "7 9" holds 2 values, not 3
  // Found by fuzz_vti: "nan" in an integer array (was undefined behaviour in the cast).
  std::string nan = doc;
  nan.replace(nan.find(">7 9<"), 5, ">7 nan<");
  EXPECT_THROW(io::vtiArrayBytes(io::parseVti(nan), 2), Error);
}

TEST(VtkJsIndex, RefusesPathsOutOfTheFolder) {
  const std::string index = R"({"vtkClass": "vtkImageData", "extent": [0, 1, 0, 1, 0, 1], "pointData": {"arrays": [
    {"data": {"dataType": "Int16Array", "size": 8, "ref": {"id": "../../etc/passwd", "basepath": "data"}}}]}})";
  EXPECT_THROW(io::parseVtkJsIndex(index), Error);
  std::string good = index;
  good.replace(good.find("../../etc/passwd"), 16, "abc");
  EXPECT_EQ(io::parseVtkJsIndex(good).type, io::SampleType::kInt16);
}

TEST(VoreenHeader, ReadsRawDataAndMetaItems) {
  const io::RawVolumeInfo info =
      io::parseVvd(R"(<VoreenData><Volumes><Volume><RawData filename="v.raw" format="float" x="2" y="3" z="4"/>
    <MetaData><MetaItem name="Spacing"><value x="0.5" y="1" z="2"/></MetaItem></MetaData></Volume></Volumes></VoreenData>)",
                   "/data");
  EXPECT_EQ(info.file, fs::path("/data/v.raw"));
  EXPECT_EQ(info.type, io::SampleType::kFloat32);
  EXPECT_EQ(info.spacing, glm::dvec3(0.5, 1, 2));
  EXPECT_THROW(io::parseVvd("<VoreenData/>", "/"), Error);
}

TEST(MghHeader, RefusesOtherVersionsAndTypes) {
  std::vector<std::byte> header(io::kMghHeaderBytes);
  EXPECT_THROW(io::parseMghHeader(header), Error);  // version 0
  header[3] = std::byte(1);
  header[19] = std::byte(1);  // nframes 1
  header[23] = std::byte(9);  // type 9
  EXPECT_THROW(io::parseMghHeader(header), Error);
  header[23] = std::byte(0);
  EXPECT_EQ(io::parseMghHeader(header).type, io::SampleType::kUint8);
}

TEST(SampleConversion, SaturatesAndSwaps) {
  Volume v(glm::ivec3(3, 1, 1), VoxelType::kUint8);
  const float source[3] = {-5.0f, 127.6f, 1e9f};
  io::convertSamples(std::as_bytes(std::span(source)), {.type = io::SampleType::kFloat32}, v, 0);
  EXPECT_EQ(v.as<uint8_t>()[0], 0);
  EXPECT_EQ(v.as<uint8_t>()[1], 128);
  EXPECT_EQ(v.as<uint8_t>()[2], 255);
  Volume w(glm::ivec3(2, 1, 1), VoxelType::kInt16);
  const unsigned char big[4] = {0xff, 0xfe, 0x01, 0x00};  // -2 and 256, big-endian
  io::convertSamples(std::as_bytes(std::span(big)), {.type = io::SampleType::kInt16, .swapBytes = true}, w, 0);
  EXPECT_EQ(w.as<int16_t>()[0], -2);
  EXPECT_EQ(w.as<int16_t>()[1], 256);
}

}  // namespace
}  // namespace voltra::test
