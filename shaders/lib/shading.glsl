// Blinn-Phong shading (seed 004, eq. 4.5-4.8) with the normalized world gradient as
// normal, two-sided (the normal is turned towards the viewer), white specular light:
//   c_out = min(c (ka + kd max(N.L, 0)) + ks max(N.H, 0)^n, 1),  H = normalize(L + V).
// blinnPhongTerms returns (ka + kd max(N.L, 0), ks max(N.H, 0)^n); a sample whose
// gradient is zero has no surface and gets (1, 0): it is left unshaded.
// C++ twin: engine/reference/shading.hpp (blinnPhongTerms, shadeColor, shadePremultiplied).
#ifndef VOLTRA_LIB_SHADING_GLSL
#define VOLTRA_LIB_SHADING_GLSL

#include "shared/raycast_params.h"

// H = normalize(L + V), or 0 when the light is exactly behind the viewer's line; constant
// along a ray, so callers compute it once per ray.
vec3 halfwayVector(vec3 view, vec3 light) {
  vec3 h = light + view;
  return h / max(length(h), 1e-30);
}

// x^n for 1 <= n <= 255 by repeated squaring. n is a specialization constant: the loop
// unrolls and the bit tests fold, leaving a few multiplications where pow() takes a
// logarithm and an exponential (measured: the bench's shaded frame 8-10% faster at n = 10).
float powInteger(float x, int n) {
  float result = 1.0;
  float square = x;  // x^(2^bit)
  for (int bit = 0; bit < 8; ++bit) {
    if (((n >> bit) & 1) != 0) result *= square;
    if ((n >> (bit + 1)) != 0) square *= square;
  }
  return result;
}

// coefficients: ka, kd, ks, shininess (> 0). The normal N = g / |g| is turned towards
// the viewer by the sign of g.V; dot products are taken with g and divided once.
// shininessPower: the shininess when it is an integer in [1, 255], else 0 (then pow()).
vec2 blinnPhongTerms(vec3 gradientWorld, bool hasSurface, vec3 view, vec3 light, vec3 halfway, vec4 coefficients,
                     int shininessPower) {
  float len = length(gradientWorld);
  float facing = dot(gradientWorld, view) < 0.0 ? -1.0 : 1.0;
  float scale = facing / max(len, 1e-30);
  float diffuse = max(dot(gradientWorld, light) * scale, 0.0);
  float cosHalfway = max(dot(gradientWorld, halfway) * scale, 0.0);
  float specular = shininessPower > 0 ? powInteger(cosHalfway, shininessPower) : pow(cosHalfway, coefficients.w);
  vec2 terms = vec2(coefficients.x + coefficients.y * diffuse, coefficients.z * specular);
  return hasSurface && len > 0.0 ? terms : vec2(1.0, 0.0);
}

// View, light and halfway vectors are constant along a ray (orthographic or not, the view
// vector is the ray's): computed once per ray. A headlight sits at the eye.
struct Lighting {
  vec3 view;
  vec3 light;
  vec3 halfway;
};

Lighting rayLighting(vec3 view, bool headlight, vec3 lightWorld) {
  Lighting lighting;
  lighting.view = view;
  lighting.light = headlight ? view : lightWorld;
  lighting.halfway = halfwayVector(lighting.view, lighting.light);
  return lighting;
}

// The terms of a sample with world gradient `gradientWorld` (zero gradients, below
// kZeroGradient in stored units, have no surface).
vec2 shadingTerms(RaycastParams params, vec3 gradientWorld, bool hasSurface, Lighting lighting, int shininessPower) {
  return blinnPhongTerms(gradientWorld, hasSurface, lighting.view, lighting.light, lighting.halfway,
                         vec4(params.ambient, params.diffuse, params.specular, params.shininess), shininessPower);
}

// Straight colour.
vec3 shadeColor(vec3 color, vec2 terms) { return min(color * terms.x + terms.y, vec3(1.0)); }

// Premultiplied colour of opacity alpha (pre-classified samples).
vec3 shadePremultiplied(vec3 color, float alpha, vec2 terms) {
  return min(color * terms.x + alpha * terms.y, vec3(alpha));
}

#endif
