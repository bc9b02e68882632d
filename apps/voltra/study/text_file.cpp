#include "study/text_file.hpp"

#include <fstream>

#include "core/error.hpp"

namespace voltra::app {

void writeTextFile(const std::filesystem::path& path, std::string_view contents) {
  std::error_code ec;
  const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    fail("'", path.string(), "': folder '", parent.string(), "' does not exist");
  const auto temporary = parent / concat(".", path.filename().string(), ".partial");
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) fail("cannot write '", path.string(), "'");
    out.write(contents.data(), std::streamsize(contents.size()));
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ec);
      fail("cannot write '", path.string(), "'");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    fail("cannot move '", path.string(), "' into place: ", ec.message());
  }
}

}  // namespace voltra::app
