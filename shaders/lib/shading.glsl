// Blinn-Phong shading (seed 004, eq. 4.5-4.8) with the normalized world gradient as
// normal, two-sided (the normal is turned towards the viewer), white specular light:
//   c_out = min(c (ka + kd max(N.L, 0)) + ks max(N.H, 0)^n, 1),  H = normalize(L + V).
// blinnPhongTerms returns (ka + kd max(N.L, 0), ks max(N.H, 0)^n); a sample whose
// gradient is zero has no surface and gets (1, 0): it is left unshaded.
// C++ twin: engine/reference/shading.hpp.
#ifndef VOLTRA_LIB_SHADING_GLSL
#define VOLTRA_LIB_SHADING_GLSL

// coefficients: ka, kd, ks, shininess (> 0)
vec2 blinnPhongTerms(vec3 gradientWorld, bool hasSurface, vec3 view, vec3 light, vec4 coefficients) {
  float len = length(gradientWorld);
  vec3 normal = gradientWorld / max(len, 1e-30);
  normal = dot(normal, view) < 0.0 ? -normal : normal;
  float diffuse = max(dot(normal, light), 0.0);
  vec3 halfway = light + view;  // zero when the light is exactly behind the viewer's line
  halfway /= max(length(halfway), 1e-30);
  float specular = pow(max(dot(normal, halfway), 0.0), coefficients.w);
  vec2 terms = vec2(coefficients.x + coefficients.y * diffuse, coefficients.z * specular);
  return hasSurface && len > 0.0 ? terms : vec2(1.0, 0.0);
}

// Straight colour.
vec3 shadeColor(vec3 color, vec2 terms) { return min(color * terms.x + terms.y, vec3(1.0)); }

// Premultiplied colour of opacity alpha (pre-classified samples).
vec3 shadePremultiplied(vec3 color, float alpha, vec2 terms) {
  return min(color * terms.x + alpha * terms.y, vec3(alpha));
}

#endif
