// What splats and lines leave in the geometry layer, per fragment of premultiplied colour c
// at depth d: the colour (blended over), the depth moments (alpha d, alpha), summed, whose
// ratio is the layer's depth where the raycaster inserts it; or, for weighted blended
// order-independent transparency (McGuire and Bavoil 2013), the weighted colour sum and the
// revealage product. The weight favours what is near: w = alpha clamp(0.03 / (1e-5 + z^4),
// 1e-2, 3e3), z the depth over the volume's depth range. C++ twin:
// engine/reference/geometry_layer.hpp (oitWeight, resolveOit).
#ifndef VOLTRA_LIB_GEOMETRY_LAYER_GLSL
#define VOLTRA_LIB_GEOMETRY_LAYER_GLSL

vec2 depthMoments(vec4 premultiplied, float depth) { return vec2(premultiplied.a * depth, premultiplied.a); }

float oitWeight(float depth, float depthScale, float alpha) {
  float z = depth / depthScale;
  return alpha * clamp(0.03 / (1e-5 + z * z * z * z), 1e-2, 3e3);
}

// The accumulation's colour and the revealage (the product of 1 - alpha): premultiplied.
vec4 resolveOit(vec4 accumulated, float revealage) {
  vec3 average = accumulated.rgb / max(accumulated.a, 1e-30);
  float alpha = 1.0 - revealage;
  return vec4(average * alpha, alpha);
}

#endif
