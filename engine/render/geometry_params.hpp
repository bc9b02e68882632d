// The splat and line passes' parameter block (shaders/shared/geometry_params.h), filled
// from the scene, the volume, the frame's camera and the device's point limits.
#pragma once

#include "gpu/context.hpp"
#include "scene/scene.hpp"
#include "scene/view_frame.hpp"
#include "shared/geometry_params.h"
#include "volume/transfer_function.hpp"
#include "volume/volume.hpp"

namespace voltra::render {

// The point sizes the device rasterizes: its range and granularity, or 1 without largePoints.
struct PointLimits {
  float minimum = 1.0f;
  float maximum = 1.0f;
  float granularity = 1.0f;
};
PointLimits pointLimits(const gpu::Context& context);

// A splat's size per projected voxel unit: 2.5 for the Gaussian (its footprint falls to
// zero at the sprite's inscribed circle, so neighbours overlap), 1 for the flat square.
double splatSizeFactor(SplatKernel kernel);

shader::GeometryParams makeGeometryParams(const Scene& scene, const Volume& volume, const ViewFrame& frame,
                                          const TransferLut& splatLut, PointLimits limits);

}  // namespace voltra::render
