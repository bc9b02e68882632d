#include "anim/neighbourhood.hpp"

#include "core/error.hpp"

namespace voltra::anim {

glm::dvec2 histogramCoordinates(const AnimatedVoxel& voxel, double gradientMax) {
  return {voxel.intensity, gradientMax > 0.0 ? voxel.gradient / gradientMax : 0.0};
}

bool inHistogramRegion(const HistogramRegion& region, glm::dvec2 point) {
  if (const auto* rectangle = std::get_if<HistogramRectangle>(&region))
    return glm::all(glm::greaterThanEqual(point, rectangle->min)) &&
           glm::all(glm::lessThanEqual(point, rectangle->max));
  const HistogramDisc& disc = std::get<HistogramDisc>(region);
  const glm::dvec2 offset = point - disc.centre;
  return glm::dot(offset, offset) <= disc.radius * disc.radius;
}

bool inNeighbourhood(const Volume& volume, const VoxelSelection& selection, const AnimatedVoxel& voxel,
                     double gradientMax) {
  if (selection.histogram && !inHistogramRegion(*selection.histogram, histogramCoordinates(voxel, gradientMax)))
    return false;
  return selected(volume, selection, voxel.grid, volume.rawValueAt(voxel.grid));
}

std::vector<uint64_t> neighbourhoodCounts(const Volume& volume, const VoxelSelection& selection,
                                          const VoxelAttributes& attributes, const Histogram2d& histogram) {
  if (histogram.binOfVoxel.size() != attributes.voxels.size())
    fail("neighbourhood: the 2D histogram holds ", histogram.binOfVoxel.size(), " voxels, the attributes ",
         attributes.voxels.size());
  std::vector<uint64_t> counts(histogram.counts.size(), 0);
  for (std::size_t v = 0; v < attributes.voxels.size(); ++v) {
    if (inNeighbourhood(volume, selection, attributes.voxels[v], attributes.gradientMax))
      ++counts[histogram.binOfVoxel[v]];
  }
  return counts;
}

}  // namespace voltra::anim
