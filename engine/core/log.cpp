#include "core/log.hpp"

#include <atomic>
#include <cstdio>

namespace voltra::log {
namespace {
std::atomic<Level> gLevel{Level::kWarning};
}

void setLevel(Level newLevel) { gLevel = newLevel; }
Level level() { return gLevel; }

void write(Level messageLevel, std::string_view message) {
  static constexpr const char* kPrefix[] = {"error", "warning", "info", "debug"};
  std::fprintf(stderr, "voltra: %s: %.*s\n", kPrefix[static_cast<int>(messageLevel)], static_cast<int>(message.size()),
               message.data());
}

}  // namespace voltra::log
