// The one rule for which voxels exist as splats, and so which a transition animates: the
// opacity per voxel unit that the splat shader reads for the voxel's windowed value is above
// zero. plan/splat_set.cpp and anim/voxel_attributes.cpp both ask here, so they cannot differ.
#pragma once

#include "volume/bricking.hpp"
#include "volume/transfer_function.hpp"

namespace voltra {

// `splatLut` baked with a step ratio of 1 (opacity per voxel unit), as ClassificationTables::splatLut.
inline bool shownAsSplat(const TransferLut& splatLut, double windowed) { return splatLut.lookup(windowed).a > 0.0; }

// The same for a voxel's storage value.
inline bool shownAsSplat(const TransferLut& splatLut, const WindowMap& window, double storage) {
  return shownAsSplat(splatLut, window.apply(storage));
}

}  // namespace voltra
