#include "support/geometry_reference.hpp"

#include "render/geometry_params.hpp"
#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::test {

reference::PointRules devicePointRules(const gpu::Context& context) {
  const render::PointLimits limits = render::pointLimits(context);
  return {limits.minimum, limits.maximum, limits.granularity};
}

std::size_t splattedVoxelCount(const Scene& scene, const Volume& volume) {
  if (!scene.hasSplats()) return 0;
  const TransferLut lut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
  const WindowMap window = makeWindowMap(volume, scene.window->x, scene.window->y);
  glm::ivec3 end = volume.dims();
  if (scene.renderMode == RenderMode::kHybrid) end[int(scene.hybrid.axis)] = scene.hybrid.index;
  std::size_t count = 0;
  for (int z = 0; z < end.z; ++z)
    for (int y = 0; y < end.y; ++y)
      for (int x = 0; x < end.x; ++x) count += lut.lookup(window.apply(volume.storageValueAt({x, y, z}))).a > 0.0;
  return count;
}

reference::ReferenceImage geometryReference(const Scene& scene, const Volume& volume,
                                            const reference::PointRules& rules) {
  const reference::LayerImage layer = reference::renderSplatLayer(scene, volume, scene.camera, rules);
  if (scene.hasRaycast()) return reference::renderReference(scene, volume, scene.camera, &layer);
  reference::ReferenceImage image;
  image.width = scene.image.width;
  image.height = scene.image.height;
  const glm::dvec4 background = scene.image.background;
  const glm::dvec4 under(glm::dvec3(background) * background.a, background.a);
  for (const glm::dvec4& c : layer.color) image.rgba.push_back(c + (1.0 - c.a) * under);
  image.depth.assign(image.rgba.size(), std::numeric_limits<double>::infinity());
  return image;
}

}  // namespace voltra::test
