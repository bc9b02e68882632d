#include "plan/splat_stacks.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <unordered_map>

#include "core/error.hpp"
#include "volume/volume.hpp"

namespace voltra {
namespace {

// What makes two splats at rest equal: the destination's and the value's bits, the highlight.
using StackKey = std::array<uint32_t, 5>;

// FNV-1a over the key's words.
struct StackKeyHash {
  std::size_t operator()(const StackKey& key) const {
    uint64_t h = 1469598103934665603ull;
    for (const uint32_t word : key) h = (h ^ word) * 1099511628211ull;
    return std::size_t(h);
  }
};

}  // namespace

bool stacksSplats(const Scene& scene) {
  if (!scene.animation || !scene.splats.stacks || scene.shading.enabled) return false;
  const AnimationSettings& animation = *scene.animation;
  const auto pair = [&](Representation a, Representation b) { return animation.from == a && animation.to == b; };
  return !animation.endpoints && !animation.frozen &&
         (pair(Representation::kVolume, Representation::kHistogram2d) ||
          pair(Representation::kHistogram2d, Representation::kVolume));
}

SplatStacks splatStacks(const std::vector<shader::SplatRecord>& splats,
                        const std::vector<shader::TransitionRecord>& records, const VoxelMask& highlight,
                        glm::ivec3 dims, bool fromEnd) {
  if (splats.size() != records.size()) fail("stacks of ", splats.size(), " splats with ", records.size(), " records");
  SplatStacks stacks;
  stacks.fromEnd = fromEnd;
  std::unordered_map<StackKey, uint32_t, StackKeyHash> stackOf;
  std::vector<uint32_t> stackOfRecord(records.size());
  std::vector<uint64_t> sizes;
  const std::size_t n = records.size();
  // From the end at rest, so that stacks are numbered in the order of their lead members.
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = fromEnd ? n - 1 - j : j;
    const uint32_t v = splats[i].voxel;
    const bool highlighted = !highlight.empty() && highlight.at(Volume::gridOf(v, dims)) > 0.0;
    const float* d = records[i].destination;
    const StackKey key = {std::bit_cast<uint32_t>(d[0]), std::bit_cast<uint32_t>(d[1]), std::bit_cast<uint32_t>(d[2]),
                          std::bit_cast<uint32_t>(splats[i].windowed), highlighted ? 1u : 0u};
    const auto [at, added] = stackOf.try_emplace(key, uint32_t(stacks.records.size()));
    if (added) {
      stacks.records.push_back({{d[0], d[1], d[2]}, splats[i].windowed, v});
      stacks.lead.push_back(i);
      sizes.push_back(0);
    }
    stackOfRecord[i] = at->second;
    ++sizes[at->second];
  }
  stacks.memberOffsets.assign(sizes.size() + 1, 0);
  for (std::size_t s = 0; s < sizes.size(); ++s) stacks.memberOffsets[s + 1] = stacks.memberOffsets[s] + sizes[s];
  stacks.members.resize(records.size());
  std::vector<uint64_t> next(stacks.memberOffsets.begin(), stacks.memberOffsets.end() - 1);
  for (std::size_t i = 0; i < records.size(); ++i) stacks.members[next[stackOfRecord[i]]++] = i;
  return stacks;
}

StackFrame stackFrame(const SplatStacks& stacks, anim::RecordRange resting) {
  const uint64_t total = stacks.members.size();
  const uint64_t restEnd = resting.first + resting.count;
  if (restEnd > total || (stacks.fromEnd ? restEnd != total && resting.count > 0 : resting.first != 0))
    fail("splats at rest [", resting.first, ", ", restEnd, ") are not the ", stacks.fromEnd ? "end" : "start",
         " of a list of ", total);
  StackFrame frame;
  frame.stacked = resting;
  // A stack holds a member at rest when its lead member is.
  const auto atRest = [&](uint64_t record) { return record >= resting.first && record < restEnd; };
  frame.stacks = uint64_t(std::partition_point(stacks.lead.begin(), stacks.lead.end(), atRest) - stacks.lead.begin());
  frame.members.resize(frame.stacks);
  for (uint64_t s = 0; s < frame.stacks; ++s) {
    const auto first = stacks.members.begin() + std::ptrdiff_t(stacks.memberOffsets[s]);
    const auto end = stacks.members.begin() + std::ptrdiff_t(stacks.memberOffsets[s + 1]);
    frame.members[s] = uint32_t(std::lower_bound(first, end, restEnd) - std::lower_bound(first, end, resting.first));
  }
  return frame;
}

}  // namespace voltra
