// Text outputs (CSV tables) written like images and reports: to a temporary file beside
// the target, then renamed, so a failed run never leaves a half-written file.
#pragma once

#include <filesystem>
#include <string_view>

namespace voltra::app {

void writeTextFile(const std::filesystem::path& path, std::string_view contents);

}  // namespace voltra::app
