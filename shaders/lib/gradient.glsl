// Gradients of the stored value, in stored units per voxel (index space).
// Stored ("derivative first", seed 004 section 4.2): each atlas texel holds the value and
// the central differences g_i = (v(i+1) - v(i-1)) / 2 at its voxel (indices clamped to
// the volume), trilinearly interpolated like the value. For unorm16 atlases g is encoded
// as 32767 + g / 0.5 * 32767 so that 0 is exact; float atlases store g as is.
// On the fly ("interpolation first", eq. 4.4 with t = 1 voxel): central differences of the
// reconstructed function, six more fetches per sample. Both agree inside the volume;
// they differ only in the outer half voxel, where the indices clamp.
// C++ twin: engine/reference/sampling.hpp (VolumeSampler::gradient, voxelGradient).
#ifndef VOLTRA_LIB_GRADIENT_GLSL
#define VOLTRA_LIB_GRADIENT_GLSL

#include "shared/raycast_params.h"

// Below this |g| (stored units per voxel) a sample has no surface to shade: for 8- and
// 16-bit data the smallest non-zero central difference is 0.5/255 and 0.5/65535.
const float kZeroGradient = 1e-7;

vec3 decodeStoredGradient(RaycastParams params, vec3 encoded) {
  return encoded * params.gradientScale + params.gradientBias;
}

// `coord` is a normalized atlas coordinate; one voxel is `inverseAtlasSize` along each axis.
vec3 gradientOnTheFly(sampler3D atlas, vec3 coord, vec3 inverseAtlasSize) {
  vec3 ex = vec3(inverseAtlasSize.x, 0.0, 0.0);
  vec3 ey = vec3(0.0, inverseAtlasSize.y, 0.0);
  vec3 ez = vec3(0.0, 0.0, inverseAtlasSize.z);
  float dx = textureLod(atlas, coord + ex, 0.0).r - textureLod(atlas, coord - ex, 0.0).r;
  float dy = textureLod(atlas, coord + ey, 0.0).r - textureLod(atlas, coord - ey, 0.0).r;
  float dz = textureLod(atlas, coord + ez, 0.0).r - textureLod(atlas, coord - ez, 0.0).r;
  return 0.5 * vec3(dx, dy, dz);
}

// Index-space gradient -> world-space gradient scaled to one voxel unit of length
// (rows of A^-T times the voxel unit), so anisotropic spacing bends normals correctly.
vec3 gradientToWorld(RaycastParams params, vec3 g) {
  return vec3(dot(params.gradientToWorld[0], g), dot(params.gradientToWorld[1], g), dot(params.gradientToWorld[2], g));
}

#endif
