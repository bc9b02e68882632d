// The splat set without a device: the voxels of the splat region the transfer function
// shows (brute force), in index order, with their windowed values and central differences;
// a hybrid crop's box; a split outside the volume refused.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plan/splat_set.hpp"
#include "scene/scene_json.hpp"
#include "volume/generate.hpp"

namespace voltra {
namespace {

using nlohmann::json;

struct Built {
  Scene scene;
  Volume volume;
  SplatSet set;
};

Built build(const json& overrides) {
  json document = {{"volume", {{"generate", "blobs"}, {"size", {9, 7, 5}}}},
                   {"transfer_function", {{"points", {{0, 0, 0, 0, 0}, {0.45, 1, 0, 0, 0}, {0.5, 1, 1, 1, 0.5}}}}}};
  document.merge_patch(overrides);
  Scene scene = parseScene(document, ".");
  Volume volume = generateVolume("blobs", {9, 7, 5});
  resolveDefaults(scene, volume);
  const ClassificationTables tables = bakeClassificationTables(scene, volume);
  SplatSet set = buildSplatSet(scene, volume, tables);
  return {std::move(scene), std::move(volume), std::move(set)};
}

TEST(SplatSet, HoldsTheRegionsVisibleVoxelsInIndexOrder) {
  for (const json& overrides :
       {json{{"render_mode", "splats"}}, json{{"render_mode", "hybrid"}, {"hybrid", {{"axis", "y"}, {"index", 3}}}}}) {
    const Built b = build(overrides);
    const TransferLut lut = bakeTransferLut(b.scene.transferFunction, b.scene.lutSize, 1.0);
    const WindowMap window = makeWindowMap(b.volume, b.scene.window->x, b.scene.window->y);
    std::vector<uint32_t> expected;
    for (int z = 0; z < 5; ++z)
      for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 9; ++x) {
          if (b.scene.renderMode == RenderMode::kHybrid && y >= 3) continue;
          if (lut.lookup(window.apply(b.volume.storageValueAt({x, y, z}))).a > 0.0)
            expected.push_back(x + 9 * (y + 7 * z));
        }
    ASSERT_EQ(b.set.splats.size(), expected.size()) << overrides;
    ASSERT_GT(expected.size(), 0u);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const shader::SplatRecord& r = b.set.splats[i];
      ASSERT_EQ(r.voxel, expected[i]);
      const glm::ivec3 v(r.voxel % 9, (r.voxel / 9) % 7, r.voxel / 63);
      EXPECT_FLOAT_EQ(r.windowed, float(window.apply(b.volume.storageValueAt(v))));
      const auto at = [&](glm::ivec3 p) {
        return b.volume.storageValueAt(glm::clamp(p, glm::ivec3(0), glm::ivec3(8, 6, 4)));
      };
      EXPECT_FLOAT_EQ(r.gradient[1], float(0.5 * (at(v + glm::ivec3(0, 1, 0)) - at(v - glm::ivec3(0, 1, 0)))));
    }
  }
}

TEST(SplatSet, RaycastOnlyScenesHaveNone) { EXPECT_TRUE(build(json::object()).set.splats.empty()); }

TEST(SplatSet, TheHybridCropIsTheBoxAtAndAboveThePlane) {
  const Built b = build({{"render_mode", "hybrid"}, {"hybrid", {{"axis", "z"}, {"index", 2}}}});
  const CropBox crop = raycastCrop(b.scene, b.volume.dims());
  EXPECT_TRUE(crop.cropped);
  EXPECT_EQ(crop.lo, glm::dvec3(0, 0, 2));
  EXPECT_EQ(crop.hi, glm::dvec3(9, 7, 5));
  EXPECT_FALSE(
      raycastCrop(build({{"render_mode", "hybrid"}, {"hybrid", {{"axis", "z"}, {"index", 0}}}}).scene, {9, 7, 5})
          .cropped);
  try {
    build({{"render_mode", "hybrid"}, {"hybrid", {{"axis", "x"}, {"index", 10}}}});
    FAIL() << "a split past the volume's end was accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("hybrid.index 10"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voltra
