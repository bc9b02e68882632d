// What every fuzz target shares: input as text or bytes, and the rule that a voltra::Error
// is the only acceptable failure (anything else escaping, or a sanitizer report, is a bug).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/error.hpp"

namespace voltra::fuzz {

inline std::string_view text(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }
inline std::span<const std::byte> bytes(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const std::byte*>(data), size};
}

template <typename F>
int run(F&& f) {
  try {
    f();
  } catch (const voltra::Error&) {
    // A clean refusal: what bad input should get.
  }
  return 0;
}

}  // namespace voltra::fuzz
