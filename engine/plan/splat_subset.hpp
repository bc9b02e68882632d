// A splat budget (scene key splats.budget): of a splat list of N > B splats, the stable
// hashed subset of about f = B / N of them is drawn, each standing for 1/f voxels with the
// opacity they have together, 1 - (1 - a)^(1/f). Where the splats overlap densely, the
// logarithm of the transmittance through them is then right in expectation; what is left is
// noise, measured against the full frame in docs/transitions.md. The subset depends on the
// voxel index alone (the same in every frame and from every camera, so a transition does not
// flicker). The pass draws the subset's records through an index buffer, so the others cost
// nothing. GLSL twin: shaders/lib/splat_subset.glsl (the opacity).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "shared/geometry_params.h"

namespace voltra {

struct SplatSubset {
  static constexpr uint32_t kAll = 1u << 24;
  uint32_t threshold = kAll;  // a voxel is drawn where its hash's top 24 bits lie below it
  double exponent = 1.0;      // 2^24 / threshold: the voxels each drawn splat stands for

  bool all() const { return threshold >= kAll; }
};

// The subset of a list of `count` splats under `budget` (none: all of them).
SplatSubset splatSubset(std::optional<int> budget, std::size_t count);

bool keptBySubset(uint32_t voxel, const SplatSubset& subset);
double subsetOpacity(double opacity, const SplatSubset& subset);

// The list's records the subset draws, ascending; and keptBefore[i], how many of them lie
// among the first i records (i = 0 .. size), so that the records [a, b) the subset draws are
// indices[keptBefore[a] .. keptBefore[b]).
struct SubsetRecords {
  std::vector<uint32_t> indices;
  std::vector<uint32_t> keptBefore;
};
SubsetRecords subsetRecords(std::span<const shader::SplatRecord> splats, const SplatSubset& subset);

}  // namespace voltra
