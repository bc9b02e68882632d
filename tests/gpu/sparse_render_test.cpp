// Sparse volumes (OpenVDB grids) on the GPU: a sparse volume renders exactly like the
// dense volume with the same values (its atlas slots are the same bytes), the CPU
// reference agrees, and a grid whose active box would take 4 GiB dense renders from
// its few stored blocks.
#include <filesystem>

#include <gtest/gtest.h>

#include "io/vdb_reader.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "support/gpu_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/scene_builder.hpp"

namespace voltra::test {
namespace {

class SparseRender : public GpuTest {};

TEST_F(SparseRender, SparseVolumeRendersExactlyLikeItsDenseTwin) {
  for (const bool shaded : {false, true}) {
    TestScene test = buildScene({{"volume", {{"generate", "sphere"}, {"size", {37, 29, 23}}, {"type", "float32"}}},
                                 {"window", {0.0, 1.0}},
                                 {"brick_size", 16},
                                 {"shading", shaded},
                                 {"camera", {{"eye", {70, 50, 80}}, {"target", {18.5, 14.5, 11.5}}, {"fov_deg", 45}}}});
    const Volume& dense = test.volume.volume;
    Volume sparse = Volume::sparse(dense.dims(), 0.0f);
    const glm::ivec3 d = dense.dims();
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          const double v = dense.rawValueAt({x, y, z});
          if (v != 0.0) sparse.setSparseValue({x, y, z}, float(v));
        }
    ASSERT_LT(sparse.storedBlockCount(), std::size_t(5 * 4 * 3)) << "the sphere's corners should stay constant blocks";
    render::Renderer denseRenderer(context(), test.scene, dense);
    render::Renderer sparseRenderer(context(), test.scene, sparse);
    const render::Frame a = denseRenderer.render();
    const render::Frame b = sparseRenderer.render();
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_TRUE(a.rgba == b.rgba) << (shaded ? "shaded" : "unshaded") << ": sparse and dense images differ";
    EXPECT_EQ(a.samples, b.samples);
    const reference::ReferenceImage expected = reference::renderReference(test.scene, sparse);
    const std::string failure = checkImages(shaded ? "sparse shaded" : "sparse", b, expected, 2.0 / 255.0, 0.5 / 255.0);
    EXPECT_TRUE(failure.empty()) << failure;
  }
}

TEST_F(SparseRender, BillionVoxelGridRendersFromItsStoredBlocks) {
  const glm::ivec3 dims(1024, 768, 1280);
  Volume grid = Volume::sparse(dims, 0.0f);
  // An opaque cube at each end of the box's diagonal.
  for (int z = 0; z < 48; ++z)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        grid.setSparseValue({x, y, z}, 1.0f);
        grid.setSparseValue(dims - 48 + glm::ivec3(x, y, z), 1.0f);
      }
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "voltra-sparse-render-test.vdb";
  io::writeVdb(grid, file);
  TestScene test = buildScene({{"volume", {{"file", file.string()}}},
                               {"window", {0.0, 1.0}},
                               {"transfer_function", {{"points", {{0.0, 1, 1, 1, 0.0}, {1.0, 1, 0.8, 0.4, 1.0}}}}},
                               {"camera",
                                {{"projection", "orthographic"},
                                 {"eye", {512, 384, 5000}},
                                 {"target", {512, 384, 640}},
                                 {"ortho_height", 1100}}}});
  std::filesystem::remove(file);
  ASSERT_TRUE(test.volume.volume.isSparse());
  EXPECT_LT(test.volume.volume.storageBytes(), std::size_t(48) << 20);
  render::Renderer renderer(context(), test.scene, test.volume.volume);
  EXPECT_LE(renderer.stats().bricksResident, 2u * 8u) << "only the cubes' bricks belong in the atlas";
  const render::Frame frame = renderer.render();
  EXPECT_LT(frame.tilesRun, frame.tilesTotal / 4);
  // Looking down -z: the near cube at the top right of the image (+x, +y), the far one at
  // the bottom left, both opaque and lit; the middle shows the black background.
  auto redAt = [&](double u, double v) {
    const int x = int(u * frame.width), y = int(v * frame.height);
    return frame.rgba[4 * (std::size_t(y) * frame.width + x)];
  };
  const double pixelsPerVoxel = frame.height / 1100.0;
  const double cube = 48 * pixelsPerVoxel / frame.width;
  const double left = 0.5 - 512.0 * pixelsPerVoxel / frame.width;
  const double top = 0.5 - 384.0 * pixelsPerVoxel / frame.height;
  EXPECT_GT(redAt(left + 0.5 * cube, 1.0 - top - 0.5 * cube), 0.5f);  // voxels (0..47, 0..47) at the bottom left
  EXPECT_GT(redAt(1.0 - left - 0.5 * cube, top + 0.5 * cube), 0.5f);
  EXPECT_EQ(redAt(0.5, 0.5), 0.0f);
  EXPECT_EQ(redAt(left + 0.5 * cube, top + 0.5 * cube), 0.0f);  // no cube at (-x, +y)
}

}  // namespace
}  // namespace voltra::test
