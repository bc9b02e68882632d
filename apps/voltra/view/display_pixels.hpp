// The 8-bit image the window shows: a frame's premultiplied floats rounded as a PNG file
// stores them (scene/output_precision.hpp writtenValue), so the window shows what a
// screenshot holds; alpha is opaque, the frame being composited over its background.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace voltra::view {

struct DisplayPixels {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // rows top first
};

DisplayPixels toDisplayPixels(int width, int height, std::span<const float> rgba);

// The running mean of jittered frames: `mean` becomes the mean of its `count` frames and
// `next`. Both hold the same number of floats.
void accumulate(std::vector<float>& mean, int count, std::span<const float> next);

}  // namespace voltra::view
