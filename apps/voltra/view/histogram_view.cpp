#include "view/histogram_view.hpp"

#include "anim/histogram.hpp"
#include "anim/neighbourhood.hpp"
#include "core/error.hpp"

namespace voltra::view {

anim::VoxelAttributes viewedAttributes(const Scene& scene, const Volume& volume) {
  if (!scene.window) fail("2D histogram: the scene's window is not resolved");
  const WindowMap window = makeWindowMap(volume, scene.window->x, scene.window->y);
  // The splat table of plan/classification_tables.cpp: what the transition animates.
  const TransferLut splatLut = bakeTransferLut(scene.transferFunction, scene.lutSize, 1.0);
  return anim::computeVoxelAttributes(volume, window, splatLut,
                                      scene.animation ? scene.animation->select : VoxelSelection{});
}

HistogramView histogramView(const Scene& scene, const Volume& volume, const anim::VoxelAttributes& attributes,
                            int columns, int rows) {
  const anim::Histogram2d histogram = anim::histogram2d(attributes, columns, rows);
  HistogramView view;
  view.columns = columns;
  view.rows = rows;
  view.counts = histogram.counts;
  view.maxCount = histogram.maxCount;
  view.intensityRange = *scene.window;
  view.gradientMax = attributes.gradientMax * (scene.window->y - scene.window->x);
  view.neighbours.assign(view.counts.size(), 0);
  if (scene.animation && scene.animation->trajectories) {
    view.neighbours = anim::neighbourhoodCounts(volume, scene.animation->trajectories->select, attributes, histogram);
    for (const uint64_t count : view.neighbours) view.neighbourhood += count;
  }
  return view;
}

}  // namespace voltra::view
