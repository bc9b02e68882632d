// What the raycaster's library reads from the entry point's resources: the entry point
// (shaders/raycast.comp) declares the bindings and defines these functions over them,
// so the includes never name a binding. No C++ twin: declarations only (the reference
// reads its volume and tables directly, engine/reference/trace_context.hpp).
#ifndef VOLTRA_LIB_RAYCAST_INPUTS_GLSL
#define VOLTRA_LIB_RAYCAST_INPUTS_GLSL

// One voxel along each axis in atlas coordinates: the normalized coordinates of the
// sampler (1 / extent), or one texel where the atlas is loaded (a corner atlas).
vec3 atlasUnit();
// The page-table entry of a brick (shared/raycast_params.h says what it holds).
uvec4 pageEntry(ivec3 brick);
// The reconstructed atlas texel at `coord` (in atlasUnit()): value in r, and for
// four-channel atlases the stored gradient or the pre-classified colour in gba / rgba.
vec4 atlasSample(vec3 coord);
// The gradient, in stored units per voxel, of the texel `texel` read at `coord`.
vec3 atlasGradient(vec4 texel, vec3 coord);
// The transfer table's colour and opacity at a windowed value (read linearly).
vec4 transferTable(float windowed);
// The pre-integration table's premultiplied colour and opacity of a slab.
vec4 slabTable(float front, float back);
// The neighbourhood's mask at the index-space point p (kHighlight), reconstructed as the
// volume is: in [0, 1], 0 outside its box.
float highlightMask(vec3 p);
// animation.select's sphere and box at p (kSelectionMask), reconstructed the same way.
float selectionMask(vec3 p);

#endif
