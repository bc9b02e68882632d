// The raycaster's variant: the specialization constants of shaders/raycast.comp (declared
// in shaders/lib/raycast_variant.glsl), decided per scene so that the driver compiles none
// of the code a scene does not use (a MIP scene has no gradient code).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "shared/raycast_params.h"
#include "volume/transfer_ramps.hpp"

namespace voltra {

struct RaycastVariant {
  int mode = shader::kModeComposite;
  bool shading = false;
  int gradientSource = shader::kGradientNone;
  bool jitter = false;
  bool skipping = true;
  int classification = shader::kClassificationPost;
  bool gradientOpacity = false;
  bool perspective = true;
  bool headlight = true;
  bool earlyTermination = true;
  // Exact transfer function: ramp capacities and the step exponent (transfer_ramps.hpp).
  bool exactTransfer = false;
  int alphaRamps = 0;
  int colorRamps = 0;
  int stepExponent = 0;
  int shininessPower = 0;  // shading with an integer shininess in [1, 255]: x^n by squaring
  // The atlas, chosen by the scene plan (scene_plan.hpp):
  bool occupancyParts = true;     // the page table's two occupancy parts (bricks up to 64), else one box
  int cornerBits = 0;             // values fetched from a corner atlas of 8- or 16-bit corners; 0: none
  bool wholeVolumeAtlas = false;  // one atlas slot holds the whole volume (BrickLayout::wholeVolume)
  // The graphics side (render_mode, splats, lines):
  bool geometryLayer = false;   // splats and lines inserted into the march at their depth ("in_ray")
  bool crop = false;            // a hybrid split: rays see the crop box, reconstruction clamped to it
  int keep = shader::kKeepAll;  // a transition's split by value (plan/transition_plan.hpp)
  bool highlight = false;       // the trajectories' neighbourhood tinted (trajectories.highlight)
  bool selectionMask = false;   // the split tests animation.select's sphere or box
  glm::ivec2 tile{8, 8};

  bool operator==(const RaycastVariant&) const = default;
};

// What the scene asks for, before the atlas is chosen (its three members keep their
// defaults). `ramps`: the exact transfer function (exactTransfer(scene)), or null for the table.
RaycastVariant raycastVariant(const Scene& scene, const TransferRamps* ramps);

}  // namespace voltra
