// A classic DICOM slice series, made here (../shared/data has none): a CT volume in HU is
// written one file per slice with GDCM (Rescale Intercept -1024), under names in no
// particular order, then read back: voxels exact, positions, spacing and orientation.
#include <algorithm>
#include <random>

#include "io/dicom_series.hpp"
#include "io_test_support.hpp"
#include "scene/presets.hpp"

namespace voltra::test {
namespace {

class DicomSeries : public ScratchTest {
 protected:
  // 12 x 10 x 7 HU values from air to bone, obliquely oriented, anisotropic.
  static Volume ctVolume() {
    Volume v(glm::ivec3(12, 10, 7), VoxelType::kInt16);
    auto values = v.as<int16_t>();
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = int16_t(-1024 + (i * 37) % 2900);
    v.spacing = {0.7, 0.8, 2.5};
    const double c = std::cos(0.3), s = std::sin(0.3);
    v.direction = glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
    v.origin = {-40.0, 12.5, 100.0};
    return v;
  }
  // Names that sort in no relation to the slices' order.
  static std::vector<std::string> shuffledNames(int count, unsigned seed) {
    std::vector<std::string> names;
    for (int z = 0; z < count; ++z) names.push_back("IM" + std::to_string((z * 7919 + 13) % 1000) + ".dcm");
    std::shuffle(names.begin(), names.end(), std::mt19937(seed));
    return names;
  }
};

TEST_F(DicomSeries, RoundTripWithShuffledFilesGivesHounsfieldUnits) {
  const Volume original = ctVolume();
  const fs::path folder = file("ct");
  io::writeDicomSeries(original, folder, {.modality = "CT", .intercept = -1024.0, .fileNames = shuffledNames(7, 42)});
  const io::LoadedVolume loaded = loadFile(folder);
  EXPECT_EQ(loaded.info.format, "DICOM series");
  EXPECT_EQ(loaded.info.files, 7u);
  EXPECT_EQ(loaded.info.modality, "CT");
  ASSERT_TRUE(loaded.info.rescale);
  EXPECT_EQ(loaded.info.rescale->y, -1024.0);
  const Volume& v = loaded.volume;
  ASSERT_EQ(v.dims(), original.dims());
  ASSERT_TRUE(v.type() == VoxelType::kInt16 || v.type() == VoxelType::kFloat32) << voxelTypeName(v.type());
  for (std::size_t i = 0; i < original.voxelCount(); ++i)
    ASSERT_EQ(v.rawValue(i), original.rawValue(i)) << "voxel " << i;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(v.spacing[i], original.spacing[i], 1e-4) << i;
    EXPECT_NEAR(v.origin[i], original.origin[i], 1e-3) << i;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(v.direction[i][j], original.direction[i][j], 1e-5) << i << j;
  }
  // The scene's default for this series is a CT's: ct-bone and its window.
  Scene scene = parseScene({{"volume", {{"file", folder.string()}}}}, "/");
  io::adoptFileDefaults(scene.volume, loaded);
  resolveDefaults(scene, v);
  EXPECT_EQ(scene.window, findTransferPreset("ct-bone")->window);
  // ... and, the series being in patient coordinates, its default view is from the front.
  EXPECT_TRUE(loaded.info.patientFrame);
  EXPECT_LT(scene.camera.eye->y, scene.camera.target->y);
}

TEST_F(DicomSeries, GantryTiltMakesAShearedVolume) {
  Volume tilted = ctVolume();
  tilted.direction = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(0, 0.2, 1)));
  const fs::path folder = file("tilt");
  io::writeDicomSeries(tilted, folder, {.intercept = -1024.0});
  const io::LoadedVolume loaded = loadFile(folder);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(loaded.volume.direction[2][j], tilted.direction[2][j], 1e-5);
  EXPECT_NEAR(loaded.volume.spacing.z, 2.5, 1e-4);
  EXPECT_FALSE(loaded.info.notes.empty());
}

TEST_F(DicomSeries, EmptyAndForeignFoldersAreRefused) {
  const fs::path empty = file("empty");
  fs::create_directories(empty);
  expectFileError(empty, {"is empty"});
  const fs::path foreign = file("notes");
  fs::create_directories(foreign);
  std::ofstream(foreign / "readme.txt") << "no images here";
  expectFileError(foreign, {"no DICOM files"});
  // Files named .dcm that hold no DICOM.
  const fs::path fake = file("fake");
  fs::create_directories(fake);
  std::ofstream(fake / "a.dcm") << "not a DICOM file at all";
  expectFileError(fake, {"no DICOM images"});
}

TEST_F(DicomSeries, MixedSeriesAreRefusedWithTheirList) {
  const fs::path folder = file("mixed");
  Volume first = ctVolume();
  io::writeDicomSeries(
      first, folder,
      {.intercept = -1024.0, .seriesUid = "1.2.826.0.1.3680043.2.1125.1", .fileNames = shuffledNames(7, 1)});
  std::vector<std::string> other;
  for (int z = 0; z < 7; ++z) {
    std::string name = "B";  // (not "B" + ...: GCC 12 warns falsely, -Wrestrict)
    name += std::to_string(z) + ".dcm";
    other.push_back(name);
  }
  io::writeDicomSeries(first, folder,
                       {.intercept = -1024.0, .seriesUid = "1.2.826.0.1.3680043.2.1125.2", .fileNames = other});
  expectFileError(folder, {"mixes 2 series", "1.2.826.0.1.3680043.2.1125.1", "1.2.826.0.1.3680043.2.1125.2"});
}

TEST_F(DicomSeries, DuplicatePositionsAreRefused) {
  const fs::path folder = file("dup");
  const Volume v = ctVolume();
  io::writeDicomSeries(v, folder, {.intercept = -1024.0, .seriesUid = "1.2.826.0.1.3680043.2.1125.7"});
  // A copy of one slice under another name, same series and position: two acquisitions.
  fs::copy_file(folder / "slice0003.dcm", folder / "slice0003-copy.dcm");
  expectFileError(folder, {"same position"});
}

TEST_F(DicomSeries, TruncatedSliceIsRefused) {
  const fs::path folder = file("cut");
  io::writeDicomSeries(ctVolume(), folder, {.intercept = -1024.0});
  const fs::path victim = folder / "slice0004.dcm";
  std::vector<char> bytes = readBytes(victim);
  bytes.resize(bytes.size() - 100);
  std::ofstream(victim, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  try {
    loadFile(folder);
    ADD_FAILURE() << "a truncated slice was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("slice0004.dcm"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voltra::test
