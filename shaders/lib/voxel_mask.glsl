// A VoxelMask on the device (volume/voxel_mask.hpp): an R8 image over a box of index space
// from `origin`, `1 / extent` texels, read at an index-space point p with voxel centres at
// i + 1/2 in both. The raycaster samples it with the volume's filter (the highlight, the
// selection's split). C++ twin: engine/reference/voxel_mask_sampling.cpp (maskWeight).
#ifndef VOLTRA_LIB_VOXEL_MASK_GLSL
#define VOLTRA_LIB_VOXEL_MASK_GLSL

vec3 maskCoordinate(vec3 p, vec3 origin, vec3 inverseExtent) { return (p - origin) * inverseExtent; }

#endif
