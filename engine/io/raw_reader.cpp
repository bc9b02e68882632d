#include "io/raw_reader.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/byte_stream.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {

LoadedVolume readRawVolume(const RawVolumeInfo& info, const ReadOptions& options) {
  requireFile(info.file);
  SampleLayout layout{.type = info.type, .components = info.components};
  layout.component = pickComponent(info.file, info.components, options);
  layout.swapBytes = info.bigEndian && sampleSize(info.type) > 1;
  const VoxelType target = storageType(info.type);
  const std::uint64_t needed = checkVolumeSize(info.file, info.dims, layout.voxelBytes());
  const std::uintmax_t size = fileSize(info.file);
  const std::string shape = concat(info.dims[0], "x", info.dims[1], "x", info.dims[2], " ", sampleTypeName(info.type),
                                   info.components > 1 ? concat(" x ", info.components, " components") : "");
  if (size < info.headerBytes || size - info.headerBytes < needed) {
    fail("volume file ", quoted(info.file), " has ", size, " bytes, but ",
         info.headerBytes ? concat(info.headerBytes, " header bytes + ") : "", shape, " needs ",
         info.headerBytes + needed);
  }
  if (size - info.headerBytes > needed) {
    log::warning("volume file ", quoted(info.file), " has ", size - info.headerBytes - needed, " bytes more than ",
                 shape, " needs; reading the first ", needed,
                 info.headerBytes ? concat(" after ", info.headerBytes, " header bytes") : "");
  }
  Volume volume = allocateVolume(info.file, info.dims, target, readVoxelsScratchBytes(layout, target, needed));
  FileStream stream(info.file, info.headerBytes);
  readVoxels(stream, layout, volume, shape);
  volume.spacing = info.spacing;
  volume.origin = info.origin;
  volume.direction = info.direction;
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = "raw";
  loaded.info.fileType = std::string(sampleTypeName(info.type));
  loaded.info.components = info.components;
  loaded.info.component = layout.component;
  loaded.info.modality = info.modality;
  return loaded;
}

}  // namespace voltra::io
