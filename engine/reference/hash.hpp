// C++ twin of shaders/lib/hash.glsl (bit-exact).
#pragma once

#include <cstdint>

namespace voltra::reference {

inline uint32_t pcgHash(uint32_t value) {
  const uint32_t state = value * 747796405u + 2891336453u;
  const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

inline double jitterOffset(uint32_t x, uint32_t y, uint32_t seed) {
  const uint32_t h = pcgHash(x ^ pcgHash(y ^ pcgHash(seed)));
  return double(h >> 8u) * (1.0 / 16777216.0);
}

}  // namespace voltra::reference
