// What classification reads, baked from the scene: the transfer function's table, its
// ramps where composite samples evaluate it exactly, the pre-integration table, and the
// window. Pure functions of the scene and the volume; the renderer re-bakes them on edits.
#pragma once

#include <optional>

#include "scene/scene.hpp"
#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"
#include "volume/preintegration.hpp"
#include "volume/transfer_function.hpp"
#include "volume/transfer_ramps.hpp"
#include "volume/volume.hpp"

namespace voltra {

struct ClassificationTables {
  // When the shader evaluates the function exactly (ramps), only skipping reads the
  // table, its opacities raised to bound the exact function's.
  TransferLut lut;
  std::optional<TransferRamps> ramps;
  std::optional<PreintegrationTable> preintegration;
  WindowMap window;
  // Splats read colour and opacity per voxel unit (a step ratio of 1); empty without splats.
  TransferLut splatLut;

  const TransferRamps* rampsOrNull() const { return ramps ? &*ramps : nullptr; }
};

ClassificationTables bakeClassificationTables(const Scene& scene, const Volume& volume);

// What empty-space skipping leaves out for the scene's mode and tables.
SkipCriteria skipCriteria(const Scene& scene, const ClassificationTables& tables);

// Cells of value ranges are this many voxels per side (a brick size is a multiple).
constexpr int kCellSize = 8;
// Voxels around a cell whose values its samples read: pre-integration reads samples a step away.
int cellMargin(const Scene& scene);

}  // namespace voltra
