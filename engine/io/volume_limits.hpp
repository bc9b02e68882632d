// Checks that every reader makes before it allocates: the file exists and is a file, the
// header's dimensions are positive, their product does not overflow and the volume fits
// in the memory that is available now. Errors name the file and the numbers.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "volume/volume.hpp"

namespace voltra::io {

// "'path'": how error messages name files.
std::string quoted(const std::filesystem::path& path);

// Throws unless `path` is an existing regular file (or a link to one); `what` names its
// role in the message ("volume file", "data file").
void requireFile(const std::filesystem::path& path, const std::string& what = "volume file");
std::uintmax_t fileSize(const std::filesystem::path& path);

// Memory the system could give this process now (MemAvailable, else physical memory).
std::uint64_t availableMemoryBytes();

// dims from a header (any sign, any size) -> a Volume of `type`, or an error naming `file`.
// `temporaryBytes`: what the reader needs besides the volume (decoding buffers).
Volume allocateVolume(const std::filesystem::path& file, std::array<std::int64_t, 3> dims, VoxelType type,
                      std::uint64_t temporaryBytes = 0);

// The checks of allocateVolume without allocating: bytes of the volume.
std::uint64_t checkVolumeSize(const std::filesystem::path& file, std::array<std::int64_t, 3> dims,
                              std::size_t voxelBytes, std::uint64_t temporaryBytes = 0);

}  // namespace voltra::io
