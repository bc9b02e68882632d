#include "view/display_pixels.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra::view {

DisplayPixels toDisplayPixels(int width, int height, std::span<const float> rgba) {
  if (rgba.size() != std::size_t(width) * height * 4)
    fail("display: ", rgba.size(), " floats for ", width, "x", height);
  DisplayPixels out{.width = width, .height = height, .rgba = std::vector<std::uint8_t>(rgba.size())};
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    const float v = (i % 4 == 3) ? 1.0f : std::clamp(std::isfinite(rgba[i]) ? rgba[i] : 0.0f, 0.0f, 1.0f);
    // v >= 0: adding one half and truncating rounds half away from zero, as std::round.
    out.rgba[i] = static_cast<std::uint8_t>(double(v) * 255.0 + 0.5);
  }
  return out;
}

void accumulate(std::vector<float>& mean, int count, std::span<const float> next) {
  if (mean.size() != next.size()) fail("accumulate: images of ", mean.size(), " and ", next.size(), " floats");
  const float weight = 1.0f / static_cast<float>(count + 1);
  for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += (next[i] - mean[i]) * weight;
}

}  // namespace voltra::view
