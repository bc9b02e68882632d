// A sample, classified and shaded for compositing: the premultiplied colour and opacity of
// a segment `lengthRatio` steps long (post-classified, pre-classified or pre-integrated),
// Blinn-Phong shaded with the sample's gradient, its opacity corrected for the segment's
// length and scaled by gradient-magnitude modulation. C++ twin:
// engine/reference/classified_sample.cpp (classifiedSample).
#ifndef VOLTRA_LIB_CLASSIFIED_SAMPLE_GLSL
#define VOLTRA_LIB_CLASSIFIED_SAMPLE_GLSL

#include "shared/raycast_params.h"
#include "lib/classification.glsl"
#include "lib/gradient.glsl"
#include "lib/highlight.glsl"
#include "lib/opacity.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"
#include "lib/shading.glsl"
#include "lib/transition_keep.glsl"

// The slab before this sample, for pre-integration: from the windowed value `front` with
// shading terms `frontTerms`, or a constant slab of this sample's value (`constant`: the
// head or tail piece of a ray).
struct Slab {
  float front;
  vec2 frontTerms;
  bool constant;
};

// `p`: the sample's index-space point, where a transition's split and highlight read their
// masks (post-classification: the transitions' classification). `terms` returns this
// sample's shading terms (the next slab's front). Pre-integrated
// slabs are shaded with the mean of the terms at their two ends: the trapezoid rule,
// second order in the step like post-classification's midpoint rule, where the terms of
// one end alone would be first order.
vec4 classifiedSample(RaycastParams params, vec4 atlasValue, vec3 coord, Lighting lighting, float lengthRatio,
                      bool fullStep, Slab slab, vec3 p, out vec2 terms) {
  vec3 g = kNeedsGradient ? atlasGradient(atlasValue, coord) : vec3(0.0);
  vec3 gWorld = kNeedsGradient ? gradientToWorld(params, g) : vec3(0.0);
  terms = vec2(1.0, 0.0);
  if (kShading) terms = shadingTerms(params, gWorld, length(g) > kZeroGradient, lighting, kShininessPower);
  vec4 premultiplied;
  if (kPreclassified) {
    premultiplied = atlasValue;  // (c alpha_step, alpha_step) interpolated
    if (kShading) premultiplied.rgb = shadePremultiplied(premultiplied.rgb, premultiplied.a, terms);
  } else if (kPreintegrated) {
    float back = windowValue(params, atlasValue.r);
    premultiplied = slabTable(slab.constant ? back : slab.front, back);
    vec2 slabTerms = slab.constant ? terms : 0.5 * (slab.frontTerms + terms);
    if (kShading) premultiplied.rgb = shadePremultiplied(premultiplied.rgb, premultiplied.a, slabTerms);
  } else {
    float w = windowValue(params, atlasValue.r);
    vec4 c = kExactTransfer ? classifyExact(params, w, kAlphaRamps, kColorRamps, kStepExponent) : transferTable(w);
    if (kKeep != kKeepAll) {
      float inSelection = kSelectionMask ? selectionMask(p) : 1.0;
      if (!keptInGrid(params, w, length(gWorld) * params.windowScale, p, inSelection, kKeep)) c = vec4(0.0);
    }
    if (kHighlight) c.rgb = highlightedColor(c.rgb, params.highlightColor, params.highlightStrength, highlightMask(p));
    vec3 color = kShading ? shadeColor(c.rgb, terms) : c.rgb;
    premultiplied = vec4(color * c.a, c.a);
  }
  if (kGradientOpacity || !fullStep) {
    // Both rescale the extinction of the step: alpha' = 1 - (1 - alpha)^ratio, where
    // gradient-magnitude modulation contributes ratio m = clamp(|grad| scale, 0, 1).
    float ratio = fullStep ? 1.0 : lengthRatio;
    if (kGradientOpacity) ratio *= clamp(length(gWorld) * params.windowScale * params.gradientOpacityScale, 0.0, 1.0);
    float alpha = opacityForLength(premultiplied.a, ratio);
    float scale = premultiplied.a > 0.0 ? alpha / premultiplied.a : 0.0;
    premultiplied = vec4(premultiplied.rgb * scale, alpha);
  }
  return premultiplied;
}

#endif
