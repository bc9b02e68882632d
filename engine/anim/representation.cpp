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
