#include "plan/splat_set.hpp"

#include "core/error.hpp"
#include "volume/splat_visibility.hpp"

namespace voltra {

CropBox raycastCrop(const Scene& scene, glm::ivec3 volumeDims) {
  CropBox crop{glm::dvec3(0.0), glm::dvec3(volumeDims), false};
  if (scene.renderMode != RenderMode::kHybrid) return crop;
  const int axis = int(scene.hybrid.axis);
  if (scene.hybrid.index > volumeDims[axis]) {
    fail("hybrid.index ", scene.hybrid.index, " lies outside the volume (", volumeDims[axis], " voxels along ",
         nameOf(scene.hybrid.axis), ")");
  }
  crop.lo[axis] = scene.hybrid.index;
  crop.cropped = scene.hybrid.index > 0;
  return crop;
}

SplatSet buildSplatSet(const Scene& scene, const Volume& volume, const ClassificationTables& tables) {
  SplatSet set;
  if (!scene.hasSplats()) return set;
  const glm::ivec3 dims = volume.dims();
  glm::ivec3 end = dims;
  if (scene.renderMode == RenderMode::kHybrid) {
    const CropBox crop = raycastCrop(scene, dims);
    end[int(scene.hybrid.axis)] = int(crop.lo[int(scene.hybrid.axis)]);
  }
  const auto value = [&](glm::ivec3 i) { return volume.storageValueAt(glm::clamp(i, glm::ivec3(0), dims - 1)); };
  for (int z = 0; z < end.z; ++z) {
    for (int y = 0; y < end.y; ++y) {
      for (int x = 0; x < end.x; ++x) {
        const glm::ivec3 i(x, y, z);
        const double windowed = tables.window.apply(value(i));
        if (!shownAsSplat(tables.splatLut, windowed)) continue;
        shader::SplatRecord record{};
        record.voxel = uint32_t(std::size_t(x) + std::size_t(dims.x) * (std::size_t(y) + std::size_t(dims.y) * z));
        record.windowed = float(windowed);
        // Central differences with clamped neighbours: the stored gradient at the voxel.
        record.gradient[0] = float(0.5 * (value(i + glm::ivec3(1, 0, 0)) - value(i - glm::ivec3(1, 0, 0))));
        record.gradient[1] = float(0.5 * (value(i + glm::ivec3(0, 1, 0)) - value(i - glm::ivec3(0, 1, 0))));
        record.gradient[2] = float(0.5 * (value(i + glm::ivec3(0, 0, 1)) - value(i - glm::ivec3(0, 0, 1))));
        set.splats.push_back(record);
      }
    }
  }
  return set;
}

}  // namespace voltra
