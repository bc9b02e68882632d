#include "io/mgh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "io/byte_stream.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

template <typename T>
T bigEndian(std::span<const std::byte> bytes, std::size_t offset) {
  std::byte raw[sizeof(T)];
  std::memcpy(raw, bytes.data() + offset, sizeof(T));
  std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

}  // namespace

MghHeader parseMghHeader(std::span<const std::byte> bytes) {
  if (bytes.size() < kMghHeaderBytes) fail("the header is truncated (", bytes.size(), " of 284 bytes)");
  const int32_t version = bigEndian<int32_t>(bytes, 0);
  if (version != 1) fail("MGH version is ", version, ", not 1 (is this an MGH file?)");
  MghHeader h;
  for (int i = 0; i < 3; ++i) h.dims[i] = bigEndian<int32_t>(bytes, 4 + 4 * i);
  h.frames = bigEndian<int32_t>(bytes, 16);
  if (h.frames < 1) fail("nframes is ", h.frames);
  const int32_t type = bigEndian<int32_t>(bytes, 20);
  switch (type) {
    case 0: h.type = SampleType::kUint8; break;
    case 1: h.type = SampleType::kInt32; break;
    case 3: h.type = SampleType::kFloat32; break;
    case 4: h.type = SampleType::kInt16; break;
    default: fail("MGH voxel type ", type, " is not supported (0 uchar, 1 int, 3 float and 4 short are)");
  }
  h.goodRas = bigEndian<int16_t>(bytes, 28) > 0;
  if (h.goodRas) {
    for (int i = 0; i < 3; ++i) h.spacing[i] = bigEndian<float>(bytes, 30 + 4 * i);
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) h.mdc[c][r] = bigEndian<float>(bytes, 42 + 12 * c + 4 * r);
    }
    for (int i = 0; i < 3; ++i) h.centreRas[i] = bigEndian<float>(bytes, 78 + 4 * i);
  } else {
    // FreeSurfer's default orientation for a header without RAS (coronal, conformed).
    h.mdc = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
  }
  for (int i = 0; i < 3; ++i) {
    if (!(h.spacing[i] > 0.0) || !std::isfinite(h.spacing[i])) fail("voxel size ", i, " is ", h.spacing[i]);
    const double length = glm::length(h.mdc[i]);
    if (!(length > 1e-6) || !std::isfinite(length)) fail("direction cosine column ", i, " has length ", length);
    h.mdc[i] /= length;
  }
  if (!std::isfinite(h.centreRas.x) || !std::isfinite(h.centreRas.y) || !std::isfinite(h.centreRas.z))
    fail("c_ras is not finite");
  return h;
}

LoadedVolume readMgh(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("MGH file ", quoted(file), ": ");
  auto stream = openByteStream(file, 0, isGzipFile(file));
  std::vector<std::byte> headerBytes(kMghHeaderBytes);
  headerBytes.resize(stream->read(headerBytes));
  MghHeader header;
  try {
    header = parseMghHeader(headerBytes);
  } catch (const Error& error) {
    fail(where, error.what());
  }
  SampleLayout layout{.type = header.type, .swapBytes = sampleSize(header.type) > 1};
  const int frame = pickComponent(file, int(header.frames), options, "frames");
  const VoxelType target = storageType(header.type);
  const std::uint64_t frameBytes = checkVolumeSize(file, header.dims, layout.voxelBytes());
  Volume volume = allocateVolume(file, header.dims, target, readVoxelsScratchBytes(layout, target, frameBytes));
  const std::string shape = concat("the header's ", header.dims[0], "x", header.dims[1], "x", header.dims[2], " ",
                                   sampleTypeName(header.type), header.frames > 1 ? concat(" frame ", frame) : "");
  stream->skip(std::uint64_t(frame) * frameBytes, shape);
  readVoxels(*stream, layout, volume, shape);
  stream->finish();

  // vox2ras: voxel (i, j, k) centre -> c_ras + M ((i, j, k) - dims / 2), M = Mdc diag(spacing).
  const glm::dmat3 m = header.mdc * glm::dmat3(glm::dvec3(header.spacing.x, 0, 0), glm::dvec3(0, header.spacing.y, 0),
                                               glm::dvec3(0, 0, header.spacing.z));
  const glm::dvec3 half(header.dims[0] / 2.0, header.dims[1] / 2.0, header.dims[2] / 2.0);
  const glm::dvec3 centre0Ras = header.centreRas - m * half;
  const glm::dmat3 flip(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));  // RAS -> LPS
  volume.spacing = header.spacing;
  volume.direction = flip * header.mdc;
  volume.origin = flip * centre0Ras - volume.direction * (0.5 * header.spacing);

  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = isGzipFile(file) ? "FreeSurfer MGZ" : "FreeSurfer MGH";
  loaded.info.fileType = std::string(sampleTypeName(header.type));
  loaded.info.components = int(header.frames);
  loaded.info.component = frame;
  loaded.info.patientFrame = true;  // RAS (or FreeSurfer's conformed default), now LPS
  if (!header.goodRas) loaded.info.notes.push_back("no RAS in the header: FreeSurfer's default coronal orientation");
  return loaded;
}

}  // namespace voltra::io
