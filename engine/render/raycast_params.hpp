// The raycaster's per-frame parameter block (shaders/shared/raycast_params.h), filled from
// the scene, the frame's ray geometry, the brick and atlas layouts and the tables.
#pragma once

#include <glm/glm.hpp>

#include "plan/splat_set.hpp"
#include "plan/transition_plan.hpp"
#include "render/mask_image.hpp"
#include "scene/ray_geometry.hpp"
#include "scene/scene.hpp"
#include "shared/raycast_params.h"
#include "volume/bricking.hpp"
#include "volume/transfer_ramps.hpp"

namespace voltra::render {

struct ParamsInputs {
  const Scene* scene = nullptr;
  const RayGeometry* geometry = nullptr;
  const BrickLayout* bricks = nullptr;
  const AtlasLayout* atlas = nullptr;
  WindowMap window;
  glm::dvec2 gradientDecode{1.0, 0.0};
  glm::dvec2 lutCoordinates{1.0, 0.0};             // transfer table
  glm::dvec2 preintegrationCoordinates{1.0, 0.0};  // pre-integration table
  const TransferRamps* ramps = nullptr;            // exact transfer function, if used
  CropBox crop;                                    // the raycaster's box (a hybrid split crops it)
  RaycastKeep keep;                                // a transition's split by value
  const MaskImage* highlight = nullptr;            // the neighbourhood to tint (trajectories.highlight)
  const MaskImage* selection = nullptr;            // animation.select's sphere and box (the split)
};

shader::RaycastParams makeRaycastParams(const ParamsInputs& inputs);

}  // namespace voltra::render
