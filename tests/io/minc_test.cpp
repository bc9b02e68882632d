// MINC2 files made here with libminc2 itself (the library ITK's MINC reader uses), in MINC's
// RAS world with oblique direction cosines: voxels and the geometry in voltra's LPS frame.
#include <minc2.h>

#include "io_test_support.hpp"

namespace voltra::test {
namespace {

class Minc : public ScratchTest {
 protected:
  // 4 x 3 x 2 int16 voxels; x and y rotated by atan(3/4) about z; starts and steps per axis.
  fs::path writeMinc(const std::string& name) {
    const fs::path path = file(name);
    midimhandle_t dims[3];
    const char* names[3] = {"zspace", "yspace", "xspace"};  // slowest first
    const int sizes[3] = {2, 3, 4};
    const double starts[3] = {30, 20, 10}, steps[3] = {4, 3, 2};
    const double cosines[3][3] = {{0, 0, 1}, {-0.6, 0.8, 0}, {0.8, 0.6, 0}};
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(micreate_dimension(names[i], MI_DIMCLASS_SPATIAL, MI_DIMATTR_REGULARLY_SAMPLED, sizes[i], &dims[i]), 0);
      miset_dimension_start(dims[i], starts[i]);
      miset_dimension_separation(dims[i], steps[i]);
      miset_dimension_cosines(dims[i], const_cast<double*>(cosines[i]));
    }
    mihandle_t volume;
    EXPECT_GE(micreate_volume(path.string().c_str(), 3, dims, MI_TYPE_SHORT, MI_CLASS_REAL, nullptr, &volume), 0);
    EXPECT_GE(micreate_volume_image(volume), 0);
    miset_volume_valid_range(volume, 32767, -32768);
    miset_volume_range(volume, 32767, -32768);  // real values = voxel values
    std::vector<short> values(24);
    for (int i = 0; i < 24; ++i) values[i] = short(i * 10 - 50);
    misize_t start[3] = {0, 0, 0}, count[3] = {2, 3, 4};
    EXPECT_GE(miset_voxel_value_hyperslab(volume, MI_TYPE_SHORT, start, count, values.data()), 0);
    miclose_volume(volume);
    return path;
  }
};

TEST_F(Minc, Minc2VoxelsAndGeometryInLps) {
  const io::LoadedVolume loaded = loadFile(writeMinc("t1.mnc"));
  EXPECT_EQ(loaded.info.format, "MINC2");
  EXPECT_EQ(loaded.info.fileType, "int16");
  EXPECT_TRUE(loaded.info.patientFrame);
  const Volume& v = loaded.volume;
  ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 2));
  for (int i = 0; i < 24; ++i) ASSERT_EQ(v.as<int16_t>()[i], i * 10 - 50) << i;  // xspace fastest
  EXPECT_EQ(v.spacing, glm::dvec3(2, 3, 4));
  // RAS (x, y, z) is LPS (-x, -y, z): the x axis points along RAS (0.8, 0.6, 0).
  const double tolerance = 1e-6;
  EXPECT_NEAR(glm::length(v.direction[0] - glm::dvec3(-0.8, -0.6, 0)), 0.0, tolerance);
  EXPECT_NEAR(glm::length(v.direction[1] - glm::dvec3(0.6, -0.8, 0)), 0.0, tolerance);
  EXPECT_NEAR(glm::length(v.direction[2] - glm::dvec3(0, 0, 1)), 0.0, tolerance);
  // Voxel 0's centre: the starts along the cosines, 10 x (0.8, 0.6, 0) + 20 x (-0.6, 0.8, 0) +
  // 30 x (0, 0, 1) = RAS (-4, 22, 30), LPS (4, -22, 30).
  const glm::dvec3 centre0 = v.origin + v.indexToWorld() * glm::dvec3(0.5);
  EXPECT_NEAR(glm::length(centre0 - glm::dvec3(4, -22, 30)), 0.0, tolerance);
}

TEST_F(Minc, BrokenFilesAreRefusedNamingTheFile) {
  std::vector<char> bytes = readBytes(writeMinc("good.mnc"));
  bytes.resize(bytes.size() / 2);
  expectFileError(writeBytes("half.mnc", bytes), {"MINC file", "cannot be opened"});
  expectFileError(writeText("text.mnc", "not a MINC file"), {"MINC file", "cannot be opened"});
}

}  // namespace
}  // namespace voltra::test
