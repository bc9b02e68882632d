// Illuminated lines (Zoeckler, Stalling and Hege 1996): a line has a normal in every
// direction perpendicular to its tangent T; the one in the plane of T and L gives
//   L.N = sqrt(1 - (L.T)^2)                                            (eq. 4.11)
// and over all normals the largest reflection of L towards V is
//   max V.R = sqrt(1 - (L.T)^2) sqrt(1 - (V.T)^2) - (L.T)(V.T),
// the thesis's eq. 4.12 with its sign corrected (transitions.md E7: as printed it is off by
// up to 2). Terms as Blinn-Phong's: (ka + kd (L.N)^p, ks max(V.R, 0)^n).
// C++ twin: engine/reference/line_lighting.hpp (lineLightingTerms).
#ifndef VOLTRA_LIB_LINE_LIGHTING_GLSL
#define VOLTRA_LIB_LINE_LIGHTING_GLSL

#include "lib/shading.glsl"

vec2 lineLightingTerms(vec3 tangent, vec3 light, vec3 view, vec4 coefficients, float diffuseExponent,
                       int shininessPower) {
  float lt = dot(light, tangent);
  float vt = dot(view, tangent);
  float sinL = sqrt(max(1.0 - lt * lt, 0.0));
  float sinV = sqrt(max(1.0 - vt * vt, 0.0));
  float diffuse = diffuseExponent == 1.0 ? sinL : pow(sinL, diffuseExponent);
  float reflection = max(sinL * sinV - lt * vt, 0.0);
  float specular = shininessPower > 0 ? powInteger(reflection, shininessPower) : pow(reflection, coefficients.w);
  return vec2(coefficients.x + coefficients.y * diffuse, coefficients.z * specular);
}

#endif
