// Which pixel an invocation renders: each workgroup runs one tile of the tile list (the
// tiles whose rays can meet contributing bricks; the others were cleared to the
// background), and the lanes of a subgroup of 8 take a 2 x 4 pixel block. C++ twin:
// engine/render/screen_tiles.hpp (packTile).
#ifndef VOLTRA_LIB_TILES_GLSL
#define VOLTRA_LIB_TILES_GLSL

// The dispatch is 2D only when the list is longer than a dispatch row; groups past its end
// fall outside the image. `packed`: the list's entry for this group, x | y << 16.
uvec2 tileOrigin(uint packed, bool inList) {
  uvec2 tile = inList ? uvec2(packed & 0xffffu, packed >> 16u) : uvec2(0xffffu);
  return tile * gl_WorkGroupSize.xy;
}

// Rays that close together cross brick faces at nearly the same sample, which keeps the
// per-brick loops of a subgroup aligned (measured: +24% instead of +44% over an unbricked
// loop on lavapipe, 32^3 bricks).
ivec2 pixelInTile(uvec2 origin) {
  uvec2 tile = gl_WorkGroupSize.xy;
  if (tile.x % 2u != 0u || tile.y % 4u != 0u) return ivec2(origin + gl_LocalInvocationID.xy);
  uint index = gl_LocalInvocationIndex;
  uint block = index / 8u;
  uint lane = index % 8u;
  uint blocksPerRow = tile.x / 2u;
  uvec2 local = uvec2((block % blocksPerRow) * 2u + lane % 2u, (block / blocksPerRow) * 4u + lane / 2u);
  return ivec2(origin + local);
}

#endif
