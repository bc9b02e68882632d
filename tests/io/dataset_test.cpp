// Every dataset of ../shared/data opens with the dimensions, type, spacing and value range
// that ../shared/data/README.md states (ranges there are stored values, before rescale).
#include <cmath>

#include "io_test_support.hpp"

namespace voltra::test {
namespace {

struct Dataset {
  const char* path;
  glm::ivec3 dims;
  const char* fileType;
  VoxelType memoryType;
  glm::dvec3 spacing;
  double min, max;  // in memory (after a rescale)
  const char* format;
  bool patientFrame;  // the header orients the volume in the patient (README: space, qform/sform, ...)
};

// shear.nii.gz: stored 0..255 with scl_slope 7.1098 and scl_inter -1024, so in HU
// -1024 .. 255 * 7.1098 - 1024 = 788.999.
const Dataset kDatasets[] = {
    {"nucleon/nucleon.nrrd", {41, 41, 41}, "uint8", VoxelType::kUint8, {1, 1, 1}, 0, 249, "NRRD", false},
    {"walnut/walnut.vvd",
     {128, 96, 114},
     "uint16",
     VoxelType::kUint16,
     {0.015625, 0.015625, 0.015625},
     0,
     22526,
     "Voreen",
     false},
    {"ironProt.vtk", {68, 68, 68}, "uint8", VoxelType::kUint8, {1, 1, 1}, 0, 255, "VTK legacy", false},
    {"hydrogen.vti", {64, 64, 64}, "float32", VoxelType::kFloat32, {1, 1, 1}, 0.0, 1.0, "VTK XML", false},
    {"frog/frogtissue.mhd", {500, 470, 136}, "uint8", VoxelType::kUint8, {1, 1, 1.5}, 0, 29, "MetaImage", false},
    {"shear.nii.gz",
     {306, 422, 54},
     "uint8",
     VoxelType::kFloat32,
     {0.4824, 0.4824, 2.3708},
     -1024,
     788.999,
     "NIfTI-1",
     true},
    {"FLAIR.nrrd", {124, 160, 140}, "uint8", VoxelType::kUint8, {1, 1, 1}, 0, 255, "NRRD", true},
    {"MNI152_2009_template.nii.gz", {193, 229, 193}, "int16", VoxelType::kInt16, {1, 1, 1}, 0, 1570, "NIfTI-1", true},
    {"mha.mha", {64, 64, 37}, "int16", VoxelType::kInt16, {3.4375, 3.4375, 3.8}, 0, 6690, "MetaImage", true},
    {"LIDC2.vti", {256, 256, 133}, "uint8", VoxelType::kUint8, {1.40625, 1.40625, 2.5}, 0, 255, "vtk.js", false},
    {"brainmask.mgz", {256, 256, 256}, "uint8", VoxelType::kUint8, {1, 1, 1}, 0, 250, "FreeSurfer", true},
    {"enh.dcm", {64, 64, 6}, "uint16", VoxelType::kUint16, {3.375, 3.375, 2.4}, 0, 1195, "DICOM", true},
};

// Test names and messages show the path, not the struct's bytes.
void PrintTo(const Dataset& d, std::ostream* out) { *out << d.path; }

class SharedDataset : public ::testing::TestWithParam<Dataset> {};

TEST_P(SharedDataset, OpensAsTheReadmeSays) {
  const Dataset& d = GetParam();
  const io::LoadedVolume loaded = loadFile(dataPath(d.path));
  const Volume& volume = loaded.volume;
  EXPECT_EQ(volume.dims(), d.dims);
  EXPECT_EQ(loaded.info.fileType, d.fileType);
  EXPECT_EQ(volume.type(), d.memoryType);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(volume.spacing[i], d.spacing[i], 1e-4) << "spacing " << i;
  const ValueRange range = volume.range();
  // (shear.nii.gz's slope is a float32: 7.1098 is 7.10980033..., hence 2e-3.)
  EXPECT_NEAR(range.min, d.min, 2e-3);
  EXPECT_NEAR(range.max, d.max, 2e-3);
  EXPECT_EQ(loaded.nonFiniteVoxels, 0u);
  EXPECT_NE(loaded.info.format.find(d.format), std::string::npos) << loaded.info.format;
  EXPECT_GT(loaded.info.loadMs, 0.0);
  EXPECT_EQ(loaded.info.patientFrame, d.patientFrame);
}

std::string datasetName(const ::testing::TestParamInfo<Dataset>& info) {
  std::string name = info.param.path;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Readme, SharedDataset, ::testing::ValuesIn(kDatasets), datasetName);

TEST(SharedDatasets, CtHeadersGiveHounsfieldUnitsAndTheCtModality) {
  const io::LoadedVolume shear = loadFile(dataPath("shear.nii.gz"));
  ASSERT_TRUE(shear.info.rescale);
  EXPECT_NEAR(shear.info.rescale->x, 7.1098, 1e-4);
  EXPECT_EQ(shear.info.rescale->y, -1024.0);
  EXPECT_EQ(shear.info.modality, "CT");
  // Stored 1 -> -1016.89 HU: every value is stored * slope + intercept.
  const auto values = shear.volume.as<float>();
  for (std::size_t i = 0; i < values.size(); i += 4099) {
    const double stored = (values[i] + 1024.0) / 7.1098;
    EXPECT_NEAR(stored, std::round(stored), 1e-3);
  }
  EXPECT_EQ(loadFile(dataPath("enh.dcm")).info.modality, "MR");
  EXPECT_EQ(loadFile(dataPath("MNI152_2009_template.nii.gz")).info.modality, "");  // scl_slope 0: no scaling
}

TEST(SharedDatasets, KnownVoxelsHaveTheirStoredValues) {
  // Spot checks against the stored bytes: nucleon.raw and walnut.raw are headerless.
  const io::LoadedVolume nucleon = loadFile(dataPath("nucleon/nucleon.nrrd"));
  const std::vector<char> raw = readBytes(dataPath("nucleon/nucleon.raw"));
  ASSERT_EQ(raw.size(), nucleon.volume.voxelCount());
  for (std::size_t i = 0; i < raw.size(); i += 97) ASSERT_EQ(nucleon.volume.as<uint8_t>()[i], uint8_t(raw[i])) << i;
  const io::LoadedVolume walnut = loadFile(dataPath("walnut/walnut.vvd"));
  const std::vector<char> walnutRaw = readBytes(dataPath("walnut/walnut.raw"));
  ASSERT_EQ(walnutRaw.size(), walnut.volume.bytes().size());
  EXPECT_EQ(std::memcmp(walnutRaw.data(), walnut.volume.bytes().data(), walnutRaw.size()), 0);
}

}  // namespace
}  // namespace voltra::test
