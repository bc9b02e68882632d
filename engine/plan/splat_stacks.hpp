// Stacks of a transition's splats at rest in its 2D histogram (docs/transitions.md, "Stacks
// of splats at rest in the histogram"): there every voxel of a bin sits at the bin's centre, and
// unshaded voxels of one value (and one highlight) have one colour, so those at rest (the
// arrived, or in a reverse transition those not yet departed) are n equal splats at one
// place, which one point drawn with the closed form of n blends replaces
// (shaders/lib/splat_stack.glsl). Built once per classification from the splat list; per
// frame, how many members of each stack are at rest. Pure functions (no device).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "anim/transition.hpp"
#include "scene/scene.hpp"
#include "shared/geometry_params.h"
#include "volume/voxel_mask.hpp"

namespace voltra {

struct SplatStacks {
  // The splats at rest are a prefix of the splat list (forward: the arrived) or a suffix
  // (reverse: not yet departed). The stacks are in the order of their members nearest that
  // end (`lead`), so the stacks holding a member at rest are a prefix of the stacks.
  bool fromEnd = false;
  std::vector<shader::StackRecord> records;
  std::vector<uint64_t> lead;           // per stack, its first member (forward) or last (reverse)
  std::vector<uint64_t> memberOffsets;  // stack s: members[memberOffsets[s], memberOffsets[s + 1])
  std::vector<uint64_t> members;        // records of the splat list, ascending within a stack
  bool empty() const { return records.empty(); }
};

// Whether a scene's transition draws its splats at rest in the histogram as stacks: between
// the volume and the 2D histogram either way, unshaded (a stack's members differ in their
// gradients), not frozen (frozen splats rest at their own voxels) and splats.stacks.
bool stacksSplats(const Scene& scene);

// The splat list's records grouped by equal destination (the histogram's end of their
// curves), windowed value and highlight (the `highlight` mask's value at the voxel, over a
// grid of `dims`): members of a stack draw the same splat there.
SplatStacks splatStacks(const std::vector<shader::SplatRecord>& splats,
                        const std::vector<shader::TransitionRecord>& records, const VoxelMask& highlight,
                        glm::ivec3 dims, bool fromEnd);

struct StackFrame {
  anim::RecordRange stacked;      // the records at rest, which the stacks stand for
  uint64_t stacks = 0;            // stacks [0, stacks) hold some of them
  std::vector<uint32_t> members;  // per stack drawn, its members among them
};

// The frame whose records `resting` are at rest: a prefix of the list, or with fromEnd a suffix.
StackFrame stackFrame(const SplatStacks& stacks, anim::RecordRange resting);

}  // namespace voltra
