// Per-pixel random numbers for jittering the ray start.
// PCG hash (Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020): a 32-bit
// LCG step followed by a permutation. C++ twin: engine/reference/hash.hpp.
#ifndef VOLTRA_LIB_HASH_GLSL
#define VOLTRA_LIB_HASH_GLSL

uint pcgHash(uint value) {
  uint state = value * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Offset in [0, 1) of the samples inside each step: 24 random bits, deterministic in
// (pixel, seed), so a jittered image is reproducible.
float jitterOffset(uvec2 pixel, uint seed) {
  uint h = pcgHash(pixel.x ^ pcgHash(pixel.y ^ pcgHash(seed)));
  return float(h >> 8u) * (1.0 / 16777216.0);
}

#endif
