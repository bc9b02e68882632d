#include "io/read_options.hpp"

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {

int pickComponent(const std::filesystem::path& file, int components, const ReadOptions& options, const char* noun) {
  if (components < 1) fail("volume file ", quoted(file), ": the header gives ", components, " components per voxel");
  if (!options.component) {
    if (components == 1) return 0;
    fail("volume file ", quoted(file), " has ", components, " ", noun,
         "; voltra renders one scalar volume: choose one with volume.component (0 to ", components - 1, ")");
  }
  const int component = *options.component;
  if (component < 0 || component >= components) {
    fail("volume file ", quoted(file), " has ", components, " ", noun, "; volume.component ", component,
         " is out of range (0 to ", components - 1, ")");
  }
  return component;
}

}  // namespace voltra::io
