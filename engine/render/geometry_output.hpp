// Where the splat and line passes draw: into the geometry layer (blended over, for the
// raycaster to insert at its depth), into an OIT layer, or over the finished raycast.
#pragma once

#include <vector>

#include "gpu/graphics_pipeline.hpp"
#include "gpu/rendering.hpp"
#include "render/frame_targets.hpp"
#include "render/geometry_layer.hpp"
#include "render/image_hazards.hpp"
#include "shared/geometry_params.h"

namespace voltra::render {

enum class GeometryOutput { kLayer, kOit, kOver };

struct GeometryTarget {
  GeometryOutput output = GeometryOutput::kLayer;
  const GeometryLayer* layer = nullptr;  // kLayer and kOit
  const FrameTargets* frame = nullptr;   // kOver: its colour, tested against its ray info
  bool clearsLayer = false;              // the frame's first pass into the layer

  int shaderOutput() const;  // shader::kGeometryOutput*
  std::vector<gpu::ColorAttachment> attachments() const;
  std::vector<gpu::RenderTarget> renderTargets() const;
  std::vector<ImageUse> uses() const;
  vk::Extent2D extent() const;
};

}  // namespace voltra::render
