// The chart's PNG output through cairo, written whole or not at all.
#include "plot/png_file.hpp"

#include <random>

#include "core/error.hpp"

namespace voltra::plot {

void writePngFile(cairo_surface_t* surface, const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) fail("chart '", path.string(), "': folder '", parent.string(), "' does not exist");
  if (fs::is_directory(path, ec)) fail("chart '", path.string(), "' is a folder");
  // A random suffix, so that two runs writing into one folder do not share a temporary.
  std::random_device random;
  const fs::path temporary = parent / concat(".", path.filename().string(), ".partial-", random());
  const cairo_status_t status = cairo_surface_write_to_png(surface, temporary.c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    fs::remove(temporary, ec);
    fail("cannot write chart '", path.string(), "': cairo: ", cairo_status_to_string(status));
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    fail("cannot move chart '", path.string(), "' into place: ", reason);
  }
}

}  // namespace voltra::plot
