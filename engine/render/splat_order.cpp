#include "render/splat_order.hpp"

#include <array>
#include <bit>

namespace voltra::render {
namespace {

// A key whose unsigned order is the float's order reversed (so ascending keys run far to near).
uint32_t descendingKey(float depth) {
  const uint32_t bits = std::bit_cast<uint32_t>(depth);
  const uint32_t ascending = bits & 0x80000000u ? ~bits : bits | 0x80000000u;
  return ~ascending;
}

}  // namespace

std::vector<uint32_t> backToFrontOrder(std::span<const float> depths) {
  const std::size_t n = depths.size();
  std::vector<uint32_t> keys(n), order(n), nextKeys(n), nextOrder(n);
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = descendingKey(depths[i]);
    order[i] = uint32_t(i);
  }
  for (int shift = 0; shift < 32; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (std::size_t i = 0; i < n; ++i) ++start[((keys[i] >> shift) & 255u) + 1];
    for (int b = 0; b < 256; ++b) start[b + 1] += start[b];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t to = start[(keys[i] >> shift) & 255u]++;
      nextKeys[to] = keys[i];
      nextOrder[to] = order[i];
    }
    keys.swap(nextKeys);
    order.swap(nextOrder);
  }
  return order;
}

}  // namespace voltra::render
