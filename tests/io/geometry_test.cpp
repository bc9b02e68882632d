// Geometry as voltra uses it (engine/volume/volume.hpp): world = origin + direction *
// (p * spacing), origin the corner of voxel 0. Files give the centre of voxel 0, so the
// world position of index point (0.5, 0.5, 0.5) must be what the header says.
#include <cmath>

#include "io/byte_stream.hpp"
#include "io/mgh_reader.hpp"
#include "io_test_support.hpp"

namespace voltra::test {
namespace {

glm::dvec3 voxelCentre(const Volume& v, glm::dvec3 index) {
  return v.origin + v.indexToWorld() * (index + glm::dvec3(0.5));
}

void expectNear(glm::dvec3 actual, glm::dvec3 expected, double tolerance, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << what << " [" << i << "]";
}

TEST(Geometry, OriginIsTheCornerOfVoxelZero) {
  const Volume v = loadFile(dataPath("nucleon/nucleon.nrrd")).volume;
  expectNear(v.origin, glm::dvec3(-0.5), 1e-12, "origin");  // NRRD: voxel 0 centred at 0
  expectNear(voxelCentre(v, glm::dvec3(0)), glm::dvec3(0), 1e-12, "voxel 0");
  EXPECT_EQ(v.direction, glm::dmat3(1.0));
}

TEST(Geometry, MetaImageFlippedAxis) {
  // mha.mha: TransformMatrix 1 0 0 0 -1 0 0 0 1, Offset -108.281 82.3795 -47.8356 (voxel 0's centre).
  const Volume v = loadFile(dataPath("mha.mha")).volume;
  expectNear(v.direction[0], {1, 0, 0}, 1e-12, "x axis");
  expectNear(v.direction[1], {0, -1, 0}, 1e-12, "y axis");
  expectNear(v.direction[2], {0, 0, 1}, 1e-12, "z axis");
  expectNear(voxelCentre(v, glm::dvec3(0)), {-108.281, 82.3795, -47.8356}, 1e-3, "voxel 0");
  expectNear(voxelCentre(v, {0, 1, 0}), {-108.281, 82.3795 - 3.4375, -47.8356}, 1e-3, "voxel (0, 1, 0)");
}

TEST(Geometry, NrrdObliqueDirections) {
  // FLAIR.nrrd's space directions and space origin, in LPS as the file says.
  const Volume v = loadFile(dataPath("FLAIR.nrrd")).volume;
  const glm::dmat3 expected(glm::dvec3(-0.99359200921208746, 0.04970492721885441, -0.10151029228632795),
                            glm::dvec3(-0.016005020190061219, -0.95093665139041228, -0.30897139733494045),
                            glm::dvec3(-0.11188725988575336, -0.30536684015686016, 0.94563858529983524));
  for (int c = 0; c < 3; ++c)
    expectNear(v.indexToWorld()[c], expected[c], 1e-9, "space direction " + std::to_string(c));
  expectNear(voxelCentre(v, glm::dvec3(0)), {64.898239135742202, 110.4311447143555, -27.92553901672364}, 1e-9,
             "space origin");
  // Oblique, but a rotation: orthonormal columns.
  EXPECT_NEAR(glm::dot(v.direction[0], v.direction[1]), 0.0, 1e-6);
  EXPECT_NEAR(glm::determinant(v.direction), 1.0, 1e-6);
}

TEST(Geometry, NiftiShearSurvives) {
  // shear.nii.gz sform (RAS): srow_x 0.482422 0 0 -94.3794, srow_y 0 0.457492 0 -117.106,
  // srow_z 0 0.153075 2.37081 -102.204; voltra's world is LPS (x and y negated).
  const io::LoadedVolume loaded = loadFile(dataPath("shear.nii.gz"));
  const Volume& v = loaded.volume;
  const glm::dmat3 a = v.indexToWorld();
  expectNear(a[0], {-0.482422, 0, 0}, 1e-5, "i axis");
  expectNear(a[1], {0, -0.457492, 0.153075}, 1e-5, "j axis (tilted)");
  expectNear(a[2], {0, 0, 2.37081}, 1e-5, "k axis");
  expectNear(voxelCentre(v, glm::dvec3(0)), {94.3794, 117.106, -102.204}, 1e-3, "voxel 0");
  // The j and k axes are not orthogonal: ITK's qform rotation would have made them so.
  EXPECT_GT(std::abs(glm::dot(v.direction[1], v.direction[2])), 0.3);
  EXPECT_NEAR(v.spacing.y, 0.482422, 1e-5);
}

TEST(Geometry, NiftiSformMatchesTheMniTemplate) {
  const Volume v = loadFile(dataPath("MNI152_2009_template.nii.gz")).volume;
  expectNear(v.direction[0], {-1, 0, 0}, 1e-12, "x");  // RAS +x is LPS -x
  expectNear(v.direction[1], {0, -1, 0}, 1e-12, "y");
  expectNear(voxelCentre(v, glm::dvec3(0)), {96, 132, -78}, 1e-9, "voxel 0");
}

TEST(Geometry, VoreenOffsetIsTheCorner) {
  const Volume v = loadFile(dataPath("walnut/walnut.vvd")).volume;
  expectNear(v.origin, {-1, -0.75, -0.890625}, 1e-12, "offset");
  expectNear(v.origin + v.indexToWorld() * glm::dvec3(v.dims()), {1, 0.75, 0.890625}, 1e-12, "far corner");
}

TEST(Geometry, FreeSurferCentreIsCras) {
  const fs::path file = dataPath("brainmask.mgz");
  io::InflateReader stream(file, 0);
  std::vector<std::byte> header(io::kMghHeaderBytes);
  stream.readExactly(header, "the MGH header");
  const io::MghHeader h = io::parseMghHeader(header);
  const Volume v = loadFile(file).volume;
  // c_ras is the centre of voxel dims / 2 (FreeSurfer), in RAS; voltra's world is LPS.
  const glm::dvec3 cras(-h.centreRas.x, -h.centreRas.y, h.centreRas.z);
  expectNear(voxelCentre(v, glm::dvec3(v.dims()) / 2.0), cras, 1e-9, "c_ras");
  expectNear(v.direction[1], {0, 0, -1}, 1e-12, "coronal: rows run inferior");
}

TEST(Geometry, VtkPointsAreVoxelCentres) {
  const Volume vti = loadFile(dataPath("hydrogen.vti")).volume;
  expectNear(voxelCentre(vti, glm::dvec3(0)), glm::dvec3(0), 1e-12, "hydrogen point 0");
  const Volume vtkjs = loadFile(dataPath("LIDC2.vti")).volume;
  expectNear(voxelCentre(vtkjs, {1, 1, 1}), {1.40625, 1.40625, 2.5}, 1e-12, "LIDC2 point (1, 1, 1)");
}

TEST(Geometry, EnhancedDicomPerFrameGeometry) {
  const Volume v = loadFile(dataPath("enh.dcm")).volume;
  expectNear(v.spacing, {3.375, 3.375, 2.4}, 1e-6, "spacing");
  expectNear(voxelCentre(v, glm::dvec3(0)), {-109.79, -58.4773, -5.40356}, 1e-3, "first frame position");
}

TEST(Geometry, SceneKeysOverrideTheHeader) {
  const io::LoadedVolume loaded = load({{"file", dataPath("nucleon/nucleon.nrrd")},
                                        {"spacing", {2, 3, 4}},
                                        {"origin", {10, 20, 30}},
                                        {"direction", {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}}});
  expectNear(loaded.volume.spacing, {2, 3, 4}, 0, "spacing");
  expectNear(loaded.volume.origin, {10, 20, 30}, 0, "origin");
  expectNear(loaded.volume.direction[0], {0, 1, 0}, 0, "direction");
}

}  // namespace
}  // namespace voltra::test
