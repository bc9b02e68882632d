// A line's fragment: its colour lit by the corrected Zoeckler terms for the fragment's view
// direction (a headlight's light along it), premultiplied. C++ twin:
// engine/reference/line_lighting.hpp (lineLightingTerms; the test composes the colour).
#ifndef VOLTRA_LIB_LINE_FRAGMENT_GLSL
#define VOLTRA_LIB_LINE_FRAGMENT_GLSL

#include "shared/geometry_params.h"
#include "lib/line_lighting.glsl"

layout(constant_id = kGeometrySpecLit) const bool kLit = true;
layout(constant_id = kGeometrySpecHeadlight) const bool kHeadlight = true;
layout(constant_id = kGeometrySpecPerspective) const bool kFragmentPerspective = true;
layout(constant_id = kGeometrySpecShininessPower) const int kShininessPower = 0;

vec4 lineFragment(GeometryParams params, vec4 color, vec3 tangent, vec3 worldPosition) {
  vec3 rgb = color.rgb;
  if (kLit) {
    vec3 view = kFragmentPerspective ? normalize(params.eye - worldPosition) : -params.forward;
    vec3 light = kHeadlight ? view : params.lightWorld;
    vec2 terms = lineLightingTerms(tangent, light, view, vec4(params.ambient, params.diffuse, params.specular,
                                                              params.shininess),
                                   params.diffuseExponent, kShininessPower);
    rgb = shadeColor(rgb, terms);
  }
  return vec4(rgb * color.a, color.a);
}

#endif
