#include "io/volume_limits.hpp"

#include <fstream>
#include <limits>

#include <unistd.h>

#include "core/error.hpp"

namespace voltra::io {
namespace {

std::string mib(std::uint64_t bytes) {
  return bytes >= (std::uint64_t(1) << 30) ? concat(double(bytes) / double(1 << 30), " GiB")
                                           : concat(double(bytes) / double(1 << 20), " MiB");
}

}  // namespace

std::string quoted(const std::filesystem::path& path) { return concat("'", path.string(), "'"); }

void requireFile(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(what, " ", quoted(path), " does not exist");
  if (std::filesystem::is_directory(status)) fail(what, " ", quoted(path), " is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) fail(what, " ", quoted(path), " is not a regular file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) fail("cannot open ", what, " ", quoted(path), " (permission denied?)");
}

std::uintmax_t fileSize(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail("cannot read the size of ", quoted(path), ": ", ec.message());
  return size;
}

std::uint64_t availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t value = 0;
  std::string unit;
  while (meminfo >> key >> value >> unit) {
    if (key == "MemAvailable:") return value * 1024;
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && pageSize > 0) return std::uint64_t(pages) * std::uint64_t(pageSize);
  return std::numeric_limits<std::uint64_t>::max();
}

std::uint64_t checkVolumeSize(const std::filesystem::path& file, std::array<std::int64_t, 3> dims,
                              std::size_t voxelBytes, std::uint64_t temporaryBytes) {
  const std::string text = concat(dims[0], "x", dims[1], "x", dims[2]);
  for (int axis = 0; axis < 3; ++axis) {
    if (dims[axis] <= 0) {
      fail("volume file ", quoted(file), ": dimensions ", text, " in the header: axis ", axis, " is ",
           dims[axis] == 0 ? "zero" : "negative", " (every axis needs at least one voxel)");
    }
    if (dims[axis] > std::numeric_limits<int>::max()) {
      fail("volume file ", quoted(file), ": dimensions ", text, " in the header: axis ", axis,
           " exceeds 2^31 - 1 voxels");
    }
  }
  // Each factor is < 2^31, so x * y fits; the rest is checked by division.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t bytes = std::uint64_t(dims[0]) * std::uint64_t(dims[1]);
  if (bytes > limit / std::uint64_t(dims[2]) || bytes * std::uint64_t(dims[2]) > limit / voxelBytes) {
    fail("volume file ", quoted(file), ": dimensions ", text, " in the header: the size overflows 64 bits");
  }
  bytes = bytes * std::uint64_t(dims[2]) * voxelBytes;
  const std::uint64_t available = availableMemoryBytes();
  if (bytes > available || temporaryBytes > available - bytes) {
    fail("volume file ", quoted(file), ": a ", text, " volume needs ", mib(bytes + temporaryBytes),
         " of memory, more than the ", mib(available), " available");
  }
  return bytes;
}

Volume allocateVolume(const std::filesystem::path& file, std::array<std::int64_t, 3> dims, VoxelType type,
                      std::uint64_t temporaryBytes) {
  checkVolumeSize(file, dims, voxelSize(type), temporaryBytes);
  try {
    return Volume(glm::ivec3(int(dims[0]), int(dims[1]), int(dims[2])), type);
  } catch (const Error& error) {
    fail("volume file ", quoted(file), ": ", error.what());
  }
}

}  // namespace voltra::io
