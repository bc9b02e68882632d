#include "study/image_file.hpp"

#include <OpenImageIO/imageio.h>

#include "core/error.hpp"

namespace voltra::app {

LoadedImage readImage(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("image '", path.string(), "' does not exist");
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) fail("cannot read image '", path.string(), "': ", OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.nchannels != 3 && spec.nchannels != 4) {
    fail("image '", path.string(), "' has ", spec.nchannels, " channels; expected RGB or RGBA");
  }
  LoadedImage image{spec.width, spec.height, spec.nchannels, {}};
  image.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    fail("cannot read image '", path.string(), "': ", input->geterror());
  }
  return image;
}

}  // namespace voltra::app
