// Reading images back: the study's cached reference (EXR, float RGBA as written) and
// peers' images (8-bit RGB or RGBA PNG, taken as [0, 1]).
#pragma once

#include <filesystem>
#include <vector>

namespace voltra::app {

struct LoadedImage {
  int width = 0;
  int height = 0;
  int channels = 0;           // as stored: 3 (RGB) or 4 (RGBA)
  std::vector<float> pixels;  // width * height * channels, row 0 at the top
};

// Throws voltra::Error naming the file when it is missing, unreadable or not 3 or 4 channels.
LoadedImage readImage(const std::filesystem::path& path);

}  // namespace voltra::app
