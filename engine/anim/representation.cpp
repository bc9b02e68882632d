#include "anim/representation.hpp"

#include <algorithm>
#include <limits>

#include "core/error.hpp"

namespace voltra::anim {
namespace {

const char* missing(Representation representation) {
  return representation == Representation::kHistogram2d ? "the 2D histogram" : "its 1D histogram";
}

std::vector<glm::dvec3> barPositions(const Histogram1d& histogram, HistogramScale scale) {
  std::vector<glm::dvec3> positions(histogram.binOfVoxel.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    positions[v] = {(histogram.binOfVoxel[v] + 0.5) / histogram.bins,
                    barHeight(histogram.rankOfVoxel[v], histogram.maxCount, scale), 0.0};
  }
  return positions;
}

}  // namespace

glm::dmat4 volumePlacement(const Volume& volume) {
  const glm::dmat3 a = volume.indexToWorld();
  glm::dmat4 m(a);
  m[3] = glm::dvec4(volume.origin, 1.0);
  return m;
}

glm::dmat4 besideVolume(const Volume& volume) {
  const glm::dmat4 toWorld = volumePlacement(volume);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  const glm::dvec3 dims(volume.dims());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? dims.x : 0.0, (corner & 2) ? dims.y : 0.0, (corner & 4) ? dims.z : 0.0);
    const glm::dvec3 world(toWorld * glm::dvec4(p, 1.0));
    lo = glm::min(lo, world);
    hi = glm::max(hi, world);
  }
  const glm::dvec3 extent = hi - lo;
  const double side = std::max({extent.x, extent.y, extent.z});
  glm::dmat4 m(side);
  m[3] = glm::dvec4(hi.x + 0.1 * side, lo.y, 0.5 * (lo.z + hi.z), 1.0);
  return m;
}

glm::dmat4 placementOf(const Volume& volume, const AnimationSettings& settings, Representation representation) {
  if (representation == Representation::kVolume) return volumePlacement(volume);
  const RepresentationPlacement& placement = settings.placements[std::size_t(representation)];
  return placement.matrix ? *placement.matrix : besideVolume(volume);
}

std::vector<glm::dvec3> localPositions(Representation representation, const RepresentationInputs& inputs) {
  if (!inputs.attributes) fail("representation positions need the voxel attributes");
  switch (representation) {
    case Representation::kVolume: {
      std::vector<glm::dvec3> positions;
      positions.reserve(inputs.attributes->voxels.size());
      for (const AnimatedVoxel& voxel : inputs.attributes->voxels) positions.push_back(glm::dvec3(voxel.grid) + 0.5);
      return positions;
    }
    case Representation::kHistogramIntensity:
      if (!inputs.intensity) fail("histogram_intensity positions need ", missing(representation));
      return barPositions(*inputs.intensity, inputs.scale);
    case Representation::kHistogramGradient:
      if (!inputs.gradient) fail("histogram_gradient positions need ", missing(representation));
      return barPositions(*inputs.gradient, inputs.scale);
    case Representation::kHistogram2d: {
      if (!inputs.joint) fail("histogram2d positions need ", missing(representation));
      const Histogram2d& joint = *inputs.joint;
      std::vector<glm::dvec3> positions(joint.binOfVoxel.size());
      for (std::size_t v = 0; v < positions.size(); ++v) {
        const uint32_t bin = joint.binOfVoxel[v];
        positions[v] = {(bin % uint32_t(joint.intensityBins) + 0.5) / joint.intensityBins,
                        (bin / uint32_t(joint.intensityBins) + 0.5) / joint.gradientBins, 0.0};
      }
      return positions;
    }
  }
  return {};
}

}  // namespace voltra::anim
