#include "io/raw_reader.hpp"

#include <bit>
#include <fstream>

#include "core/error.hpp"
#include "core/log.hpp"

namespace voltra::io {

LoadedVolume readRawVolume(const RawVolumeInfo& info) {
  static_assert(std::endian::native == std::endian::little, "raw files are little-endian; add a byte swap here");
  const std::string name = info.file.string();
  std::error_code ec;
  if (!std::filesystem::exists(info.file, ec)) fail("volume file '", name, "' does not exist");
  if (std::filesystem::is_directory(info.file, ec)) fail("volume file '", name, "' is a directory");
  const auto fileSize = std::filesystem::file_size(info.file, ec);
  if (ec) fail("cannot read the size of volume file '", name, "': ", ec.message());

  Volume volume(info.dims, info.type);
  const std::uintmax_t expected = volume.bytes().size();
  if (fileSize < expected) {
    fail("volume file '", name, "' has ", fileSize, " bytes, but ", info.dims.x, "x", info.dims.y, "x", info.dims.z, " ",
         voxelTypeName(info.type), " needs ", expected);
  }
  if (fileSize > expected) {
    log::warning("volume file '", name, "' has ", fileSize - expected, " bytes more than ", info.dims.x, "x", info.dims.y,
                 "x", info.dims.z, " ", voxelTypeName(info.type), " needs; reading the first ", expected);
  }
  std::ifstream in(info.file, std::ios::binary);
  if (!in) fail("cannot open volume file '", name, "'");
  auto bytes = volume.bytes();
  constexpr std::size_t kChunk = 64u << 20;
  for (std::size_t offset = 0; offset < bytes.size(); offset += kChunk) {
    const std::size_t count = std::min(kChunk, bytes.size() - offset);
    in.read(reinterpret_cast<char*>(bytes.data() + offset), std::streamsize(count));
    if (std::size_t(in.gcount()) != count) fail("volume file '", name, "': read failed at byte ", offset + in.gcount());
  }
  volume.spacing = info.spacing;
  volume.origin = info.origin;
  LoadedVolume loaded{std::move(volume), 0};
  loaded.nonFiniteVoxels = loaded.volume.sanitizeNonFinite();
  if (loaded.nonFiniteVoxels > 0) {
    log::warning("volume file '", name, "': ", loaded.nonFiniteVoxels,
                 " NaN or infinite voxels treated as empty (set to the minimum finite value ",
                 loaded.volume.range().min, ")");
  }
  return loaded;
}

}  // namespace voltra::io
