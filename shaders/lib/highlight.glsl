// Linking (docs/transitions.md): a sample or a splat of the neighbourhood takes a tint,
// its straight colour moved towards the highlight colour by strength x h, with h in [0, 1]
// the neighbourhood's mask at its point (reconstructed as the volume is, so nearest gives 0
// or 1), before shading, so that the tinted shape stays lit. The host decides which voxels
// belong (anim::inNeighbourhood, as for the trajectories and the 2D histogram's brushing).
// C++ twin: engine/reference/highlight.cpp (highlightedColor).
#ifndef VOLTRA_LIB_HIGHLIGHT_GLSL
#define VOLTRA_LIB_HIGHLIGHT_GLSL

vec3 highlightedColor(vec3 color, vec3 highlight, float strength, float h) {
  return mix(color, highlight, strength * h);
}

// A splat's own voxel's texel of the mask over [origin, origin + extent) (0 outside): the
// raycaster's nearest reconstruction of the same mask.
float voxelHighlight(sampler3D mask, ivec3 voxel, ivec3 origin, ivec3 extent) {
  ivec3 texel = voxel - origin;
  bool inside = all(greaterThanEqual(texel, ivec3(0))) && all(lessThan(texel, extent));
  return inside ? texelFetch(mask, texel, 0).r : 0.0;
}

#endif
