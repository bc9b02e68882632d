// Multi-frame DICOM files made here with GDCM: an RT Dose whose stored integers need Dose
// Grid Scaling to become Gy, and an Enhanced MR whose frames each have their own Pixel Value
// Transformation. Values, types as stored, the rescale reported, geometry, truncation.
#include <cmath>

#include "io_test_support.hpp"
#include "support/dicom_writer.hpp"

namespace voltra::test {
namespace {

class DicomFrames : public ScratchTest {};

TEST_F(DicomFrames, RtDoseAppliesDoseGridScaling) {
  MultiFrameDicom dose{.columns = 6, .rows = 5, .frames = 4, .bitsAllocated = 32, .bitsStored = 32};
  std::vector<uint32_t> stored(6 * 5 * 4);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = uint32_t(795000 + 1000 * i);
  dose.pixels = pixelBytes(stored);
  dose.pixelSpacing = {2.0, 2.5};
  dose.frameSpacing = 3.0;
  dose.firstPosition = {-50, -40, 10};
  dose.doseGridScaling = 1e-6;
  const fs::path file = this->file("RD.dcm");
  writeMultiFrameDicom(file, dose);
  const io::LoadedVolume loaded = loadFile(file);
  EXPECT_EQ(loaded.info.format, "DICOM (RT Dose)");
  EXPECT_EQ(loaded.info.fileType, "uint32");
  EXPECT_EQ(loaded.info.modality, "RTDOSE");
  ASSERT_TRUE(loaded.info.rescale);
  EXPECT_DOUBLE_EQ(loaded.info.rescale->x, 1e-6);
  EXPECT_EQ(loaded.info.rescaleSource, "Dose Grid Scaling");
  const Volume& v = loaded.volume;
  ASSERT_EQ(v.dims(), glm::ivec3(6, 5, 4));
  ASSERT_EQ(v.type(), VoxelType::kFloat32);
  EXPECT_NEAR(v.as<float>()[0], 0.795, 1e-6);  // Gy, not 795000
  for (std::size_t i = 0; i < stored.size(); ++i) ASSERT_NEAR(v.as<float>()[i], stored[i] * 1e-6, 1e-6) << i;
  EXPECT_NEAR(v.spacing.x, 2.0, 1e-9);
  EXPECT_NEAR(v.spacing.y, 2.5, 1e-9);
  EXPECT_NEAR(v.spacing.z, 3.0, 1e-6);  // the Grid Frame Offset Vector's steps
  const glm::dvec3 centre0 = v.origin + v.indexToWorld() * glm::dvec3(0.5);
  EXPECT_NEAR(glm::length(centre0 - glm::dvec3(-50, -40, 10)), 0.0, 1e-6);
}

// Treatment planning systems export the dose as one file in a folder: opening the folder
// reads that file as it is read alone.
TEST_F(DicomFrames, FolderOfOneRtDoseIsScaled) {
  MultiFrameDicom dose{.columns = 3, .rows = 2, .frames = 2, .bitsAllocated = 32, .bitsStored = 32};
  dose.pixels = pixelBytes(std::vector<uint32_t>(12, 1500000));
  dose.doseGridScaling = 1e-6;
  fs::create_directories(file("plan"));
  writeMultiFrameDicom(file("plan") / "RD.dcm", dose);
  const io::LoadedVolume loaded = loadFile(file("plan"));
  EXPECT_EQ(loaded.info.format, "DICOM (RT Dose)");
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(3, 2, 2));
  for (std::size_t i = 0; i < 12; ++i) ASSERT_NEAR(loaded.volume.rawValue(i), 1.5, 1e-6) << i;
}

// GDCM decodes a compressed RT Dose (voltra reads uncompressed pixels only): the scaling
// must still reach the values.
TEST_F(DicomFrames, CompressedRtDoseIsScaledToo) {
  MultiFrameDicom dose{.columns = 4, .rows = 3, .frames = 2, .bitsAllocated = 16, .bitsStored = 16};
  std::vector<uint16_t> stored(4 * 3 * 2);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = uint16_t(50000 - 1000 * i);
  dose.pixels = pixelBytes(stored);
  dose.doseGridScaling = 2e-5;
  writeMultiFrameDicom(file("plain.dcm"), dose);
  compressDicomRle(file("plain.dcm"), file("rle.dcm"));
  const io::LoadedVolume loaded = loadFile(file("rle.dcm"));
  EXPECT_EQ(loaded.info.format, "DICOM (RT Dose)");
  ASSERT_TRUE(loaded.info.rescale);
  EXPECT_DOUBLE_EQ(loaded.info.rescale->x, 2e-5);
  EXPECT_EQ(loaded.info.rescaleSource, "Dose Grid Scaling");
  ASSERT_EQ(loaded.volume.dims(), glm::ivec3(4, 3, 2));
  for (std::size_t i = 0; i < stored.size(); ++i) ASSERT_NEAR(loaded.volume.rawValue(i), stored[i] * 2e-5, 1e-6) << i;
  EXPECT_NEAR(loaded.volume.spacing.z, 1.0, 1e-6);  // geometry kept through the scaling
}

MultiFrameDicom enhancedMr(int columns, int rows, int frames) {
  MultiFrameDicom mr{.columns = columns, .rows = rows, .frames = frames, .bitsStored = 12};
  std::vector<uint16_t> stored(std::size_t(columns) * rows * frames);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = uint16_t((i * 37) % 4096);
  mr.pixels = pixelBytes(stored);
  mr.pixelSpacing = {0.9, 0.8};
  mr.frameSpacing = 2.5;
  mr.firstPosition = {-20, -30, 5};
  for (int f = 0; f < frames; ++f) mr.frameRescale.push_back({0.5 + 0.25 * f, 10.0 * f});
  return mr;
}

TEST_F(DicomFrames, EnhancedMrRescalesEachFrameByItsOwnTransformation) {
  const MultiFrameDicom mr = enhancedMr(8, 6, 5);
  const fs::path file = this->file("enhanced.dcm");
  writeMultiFrameDicom(file, mr);
  const io::LoadedVolume loaded = loadFile(file);
  EXPECT_EQ(loaded.info.format, "DICOM (enhanced multi-frame)");
  EXPECT_EQ(loaded.info.fileType, "uint16");  // as stored, not the float64 of a library's rescale
  ASSERT_TRUE(loaded.info.rescale);
  EXPECT_EQ(*loaded.info.rescale, glm::dvec2(0.5, 0.0));  // frame 0's; a note says they differ
  bool noted = false;
  for (const std::string& note : loaded.info.notes) noted |= note.find("differs between frames") != std::string::npos;
  EXPECT_TRUE(noted);
  const Volume& v = loaded.volume;
  ASSERT_EQ(v.dims(), glm::ivec3(8, 6, 5));
  for (int f = 0; f < 5; ++f) {
    for (int i = 0; i < 48; ++i) {
      const std::size_t index = std::size_t(f) * 48 + std::size_t(i);
      const double storedValue = double((index * 37) % 4096);
      ASSERT_NEAR(v.rawValue(index), storedValue * (0.5 + 0.25 * f) + 10.0 * f, 1e-3) << "frame " << f;
    }
  }
  EXPECT_NEAR(v.spacing.z, 2.5, 1e-6);
}

TEST_F(DicomFrames, IntegerRescalesKeepTwoBytesAndStoredBitsAreMasked) {
  MultiFrameDicom mr = enhancedMr(4, 4, 2);
  for (auto& r : mr.frameRescale) r = {1.0, -1024.0};
  // Bits above Bits Stored (12) hold garbage, as overlay planes did: they are not values.
  for (std::size_t i = 1; i < mr.pixels.size(); i += 2) mr.pixels[i] |= 0xf0;
  const fs::path file = this->file("ct-like.dcm");
  writeMultiFrameDicom(file, mr);
  const io::LoadedVolume loaded = loadFile(file);
  EXPECT_EQ(loaded.volume.type(), VoxelType::kInt16);
  for (std::size_t i = 0; i < 32; ++i) ASSERT_EQ(loaded.volume.rawValue(i), double((i * 37) % 4096) - 1024.0) << i;
}

TEST_F(DicomFrames, TruncatedPixelDataIsRefused) {
  const fs::path file = this->file("cut.dcm");
  writeMultiFrameDicom(file, enhancedMr(8, 6, 5));
  std::vector<char> bytes = readBytes(file);
  bytes.resize(bytes.size() - 50);
  expectFileError(writeBytes("cut.dcm", bytes), {"truncated", "pixel data"});
}

}  // namespace
}  // namespace voltra::test
