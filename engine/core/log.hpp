// Minimal leveled logging to stderr. Warnings are things the user should act on
// (NaN voxels replaced, a setting clamped); info is progress, shown with --verbose.
#pragma once

#include <string_view>

#include "core/error.hpp"

namespace voltra::log {

enum class Level { kError = 0, kWarning = 1, kInfo = 2, kDebug = 3 };

void setLevel(Level level);
Level level();
void write(Level level, std::string_view message);

template <typename... Args>
void warning(Args&&... args) {
  if (level() >= Level::kWarning) write(Level::kWarning, concat(std::forward<Args>(args)...));
}
template <typename... Args>
void info(Args&&... args) {
  if (level() >= Level::kInfo) write(Level::kInfo, concat(std::forward<Args>(args)...));
}
template <typename... Args>
void debug(Args&&... args) {
  if (level() >= Level::kDebug) write(Level::kDebug, concat(std::forward<Args>(args)...));
}

}  // namespace voltra::log
