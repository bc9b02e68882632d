#include "support/image_compare.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/image_writer.hpp"

namespace voltra::test {

ImageError compareImages(const render::Frame& actual, const reference::ReferenceImage& expected) {
  ImageError error;
  double sum = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const glm::dvec4 e = expected.at(x, y);
      for (int c = 0; c < 4; ++c) {
        const double a = actual.rgba[(std::size_t(y) * actual.width + x) * 4 + c];
        const double d = std::isfinite(a) ? std::abs(a - e[c]) : 1e30;
        sum += d * d;
        ++count;
        if (d > error.maxAbs) {
          error.maxAbs = d;
          error.worstPixel = {x, y};
          error.worstChannel = c;
        }
      }
    }
  }
  error.rmse = std::sqrt(sum / double(count));
  return error;
}

std::string checkImages(const std::string& name, const render::Frame& actual, const reference::ReferenceImage& expected,
                        double maxAbs, double rmse) {
  if (actual.width != expected.width || actual.height != expected.height) return name + ": image sizes differ";
  const ImageError error = compareImages(actual, expected);
  if (error.maxAbs <= maxAbs && error.rmse <= rmse) return {};
  std::ostringstream out;
  out << name << ": max abs error " << error.maxAbs * 255 << "/255 (limit " << maxAbs * 255 << "/255) at pixel ("
      << error.worstPixel.x << ", " << error.worstPixel.y << ") channel " << error.worstChannel << ", RMSE "
      << error.rmse * 255 << "/255 (limit " << rmse * 255 << "/255)";
  const glm::dvec4 e = expected.at(error.worstPixel.x, error.worstPixel.y);
  const float* a = &actual.rgba[(std::size_t(error.worstPixel.y) * actual.width + error.worstPixel.x) * 4];
  out << "; GPU (" << a[0] << ", " << a[1] << ", " << a[2] << ", " << a[3] << ") reference (" << e.r << ", " << e.g
      << ", " << e.b << ", " << e.a << ")";
  std::error_code ec;
  std::filesystem::create_directories("test-output", ec);
  std::vector<float> expectedPixels(actual.rgba.size()), difference(actual.rgba.size());
  for (std::size_t i = 0; i < expected.rgba.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      expectedPixels[4 * i + c] = float(expected.rgba[i][c]);
      difference[4 * i + c] =
          c == 3 ? 1.0f : std::min(1.0f, 16.0f * std::abs(actual.rgba[4 * i + c] - expectedPixels[4 * i + c]));
    }
  }
  try {
    io::writeImage("test-output/" + name + "-gpu.png", actual.width, actual.height, actual.rgba);
    io::writeImage("test-output/" + name + "-reference.png", actual.width, actual.height, expectedPixels);
    io::writeImage("test-output/" + name + "-diff16.png", actual.width, actual.height, difference);
    out << " (images in test-output/)";
  } catch (const std::exception&) {
  }
  return out.str();
}

}  // namespace voltra::test
