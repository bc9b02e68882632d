// The raycaster's variant: specialization constants, folded by the driver before it
// compiles, so that code a scene does not use is not in its pipeline (a MIP scene has no
// gradient code). Chosen per scene by the scene plan. C++ twin: engine/plan/raycast_variant.hpp
// (RaycastVariant).
#ifndef VOLTRA_LIB_RAYCAST_VARIANT_GLSL
#define VOLTRA_LIB_RAYCAST_VARIANT_GLSL

#include "shared/raycast_params.h"

layout(constant_id = kSpecMode) const int kMode = kModeComposite;
layout(constant_id = kSpecShading) const bool kShading = false;
layout(constant_id = kSpecGradientSource) const int kGradientSource = kGradientNone;
layout(constant_id = kSpecJitter) const bool kJitter = false;
layout(constant_id = kSpecSkipping) const bool kSkipping = true;
layout(constant_id = kSpecClassification) const int kClassification = kClassificationPost;
layout(constant_id = kSpecGradientOpacity) const bool kGradientOpacity = false;
layout(constant_id = kSpecPerspective) const bool kPerspective = false;
layout(constant_id = kSpecHeadlight) const bool kHeadlight = true;
layout(constant_id = kSpecEarlyTermination) const bool kEarlyTermination = true;
layout(constant_id = kSpecExactTransfer) const bool kExactTransfer = false;
layout(constant_id = kSpecAlphaRamps) const int kAlphaRamps = 0;
layout(constant_id = kSpecColorRamps) const int kColorRamps = 0;
layout(constant_id = kSpecStepExponent) const int kStepExponent = 0;
layout(constant_id = kSpecShininessPower) const int kShininessPower = 0;
layout(constant_id = kSpecOccupancyParts) const bool kOccupancyParts = true;
layout(constant_id = kSpecCornerBits) const int kCornerBits = 0;
layout(constant_id = kSpecWholeVolumeAtlas) const bool kWholeVolumeAtlas = false;
layout(constant_id = kSpecGeometryLayer) const bool kGeometryLayer = false;
layout(constant_id = kSpecCrop) const bool kCrop = false;
layout(constant_id = kSpecKeep) const int kKeep = kKeepAll;
layout(constant_id = kSpecHighlight) const bool kHighlight = false;
layout(constant_id = kSpecSelectionMask) const bool kSelectionMask = false;

const bool kCornerAtlas = kCornerBits != 0;
const bool kNeedsGradient = kShading || kGradientOpacity || kKeep == kKeepByGradient;
const bool kPreclassified = kClassification == kClassificationPre;
const bool kPreintegrated = kClassification == kClassificationPreintegrated;
// Pre-integrated composite rays integrate slabs between samples, with a constant slab
// before the first sample and after the last.
const bool kSlabs = kPreintegrated && kMode == kModeComposite;

// Samples fetched together before their results are used. Eight when a sample is one
// value (measured on the bench's unshaded frame: about 5% faster than four); four when it
// is four channels with shading or a slab's state (eight made the bench's shaded frame
// 30-40% slower).
const int kMaxBatch = 8;
const int kBatch = kNeedsGradient || kPreclassified || kPreintegrated ? 4 : kMaxBatch;

#endif
