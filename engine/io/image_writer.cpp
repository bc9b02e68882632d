#include "io/image_writer.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <random>

#include <OpenImageIO/imageio.h>

#include "core/error.hpp"

namespace voltra::io {
namespace {

std::string extensionOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

void checkImagePath(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  if (ext != ".png" && ext != ".exr" && ext != ".tif" && ext != ".tiff") {
    fail("output '", path.string(), "': unknown image type '", ext, "' (use .png, .exr or .tiff)");
  }
  const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    fail("output '", path.string(), "': folder '", parent.string(), "' does not exist");
  if (std::filesystem::is_directory(path, ec)) fail("output '", path.string(), "' is a directory");
}

int imageBits(const std::filesystem::path& path) {
  checkImagePath(path);
  const std::string ext = extensionOf(path);
  return ext == ".exr" ? 32 : ext == ".png" ? 8 : 16;
}

void writeImage(const std::filesystem::path& path, int width, int height, std::span<const float> rgba) {
  checkImagePath(path);
  if (rgba.size() != std::size_t(width) * height * 4)
    fail("writeImage: pixel count does not match ", width, "x", height);
  const std::string ext = extensionOf(path);
  const int bits = imageBits(path);
  OIIO::ImageSpec spec(width, height, 4,
                       bits == 32  ? OIIO::TypeDesc::FLOAT
                       : bits == 8 ? OIIO::TypeDesc::UINT8
                                   : OIIO::TypeDesc::UINT16);
  spec.attribute("Software", "voltra");
  // The temporary keeps the extension: OpenImageIO picks the format by it.
  std::random_device random;
  const auto temporary = path.parent_path() / concat(".", path.stem().string(), ".partial-", random(), ext);
  auto output = OIIO::ImageOutput::create(temporary.string());
  if (!output) fail("cannot create an image writer for '", path.string(), "': ", OIIO::geterror());
  if (!output->open(temporary.string(), spec) || !output->write_image(OIIO::TypeDesc::FLOAT, rgba.data()) ||
      !output->close()) {
    const std::string message = output->geterror();
    output.reset();
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    fail("cannot write image '", path.string(), "': ", message);
  }
  output.reset();
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    fail("cannot move the image into place at '", path.string(), "': ", ec.message());
  }
}

}  // namespace voltra::io
