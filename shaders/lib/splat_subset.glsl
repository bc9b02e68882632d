// A splat budget's subset (scene key splats.budget, plan/splat_subset.hpp): the host draws
// a stable hashed subset of about a fraction f of the splats, and each stands for 1/f voxels
// by taking the opacity per voxel unit those voxels have together, 1 - (1 - a)^(1/f).
// C++ twin: engine/plan/splat_subset.cpp (subsetOpacity).
#ifndef VOLTRA_LIB_SPLAT_SUBSET_GLSL
#define VOLTRA_LIB_SPLAT_SUBSET_GLSL

// A budget the list fits (exponent 1) leaves the opacity exactly as it is.
float subsetOpacity(float a, float exponent) {
  return exponent == 1.0 ? a : 1.0 - pow(clamp(1.0 - a, 0.0, 1.0), exponent);
}

#endif
