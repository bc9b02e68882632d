#include "io/nifti_reader.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/byte_stream.hpp"
#include "io/nifti_header.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

// foo.hdr -> foo.img (or foo.img.gz); foo.hdr.gz -> foo.img.gz.
std::filesystem::path pairedImage(const std::filesystem::path& header) {
  std::string name = header.string();
  for (const char* suffix : {".hdr.gz", ".hdr"}) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      const std::string stem = name.substr(0, name.size() - s.size());
      for (const char* image : {".img", ".img.gz"}) {
        std::error_code ec;
        if (std::filesystem::exists(stem + image, ec)) return stem + image;
      }
      return stem + ".img";
    }
  }
  return header.string() + ".img";
}

}  // namespace

LoadedVolume readNifti(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  const std::string where = concat("NIfTI file ", quoted(file), ": ");
  auto stream = openByteStream(file, 0, isGzipFile(file));
  // sizeof_hdr (348 or 540, maybe byte-swapped) tells how much header to read: no more, so
  // that the stream stands at the extensions or the voxels.
  std::vector<std::byte> headerBytes(4);
  headerBytes.resize(stream->read(headerBytes));
  if (headerBytes.size() == 4) {
    const auto b = [&](int i) { return std::to_integer<unsigned>(headerBytes[i]); };
    const unsigned little = b(0) | b(1) << 8 | b(2) << 16 | b(3) << 24;
    const unsigned big = b(3) | b(2) << 8 | b(1) << 16 | b(0) << 24;
    const std::size_t total = little == 540 || big == 540 ? 540 : 348;
    headerBytes.resize(total);
    headerBytes.resize(4 + stream->read(std::span(headerBytes).subspan(4)));
  }
  NiftiHeader header;
  NiftiSample sample{};
  try {
    header = parseNiftiHeader(headerBytes);
    sample = niftiSample(header);
  } catch (const Error& error) {
    fail(where, error.what());
  }
  // Dimensions 4 to 7 are frames (time, then vector components): one is read.
  std::int64_t frames = 1;
  for (int i = 4; i < 8; ++i) {
    if (header.dim[i] < 1) fail(where, "dim[", i, "] is ", header.dim[i]);
    if (frames > (std::int64_t(1) << 40) / header.dim[i]) fail(where, "dim[4..7] multiply to more than 2^40 frames");
    frames *= header.dim[i];
  }
  if (frames > 1 && sample.components > 1) fail(where, "colour data with ", frames, " frames is not supported");
  SampleLayout layout{.type = sample.type, .components = sample.components, .swapBytes = header.swapped};
  int frame = 0;
  if (frames > 1) {
    frame = pickComponent(file, int(std::min<std::int64_t>(frames, 1 << 30)), options, "frames (dim[4..7])");
  } else {
    layout.component = pickComponent(file, sample.components, options, "colour components per voxel");
  }
  const auto rescale = niftiRescale(header);
  if (rescale && sample.components == 1) {
    layout.slope = rescale->x;
    layout.intercept = rescale->y;
  }
  const std::array<std::int64_t, 3> dims{header.dim[1], header.dim[2], header.dim[3]};
  const VoxelType target = storageType(sample.type, layout.slope, layout.intercept);
  const std::uint64_t frameBytes = checkVolumeSize(file, dims, layout.voxelBytes());
  Volume volume = allocateVolume(file, dims, target, readVoxelsScratchBytes(layout, target, frameBytes));

  std::filesystem::path dataFile = file;
  std::uint64_t skip = 0;
  if (header.singleFile) {
    if (header.voxOffset < headerBytes.size()) fail(where, "vox_offset ", header.voxOffset, " points into the header");
    skip = header.voxOffset - headerBytes.size();
  } else {
    dataFile = pairedImage(file);
    requireFile(dataFile, concat("NIfTI image file (the pair of ", quoted(file), ")"));
    stream = openByteStream(dataFile, 0, isGzipFile(dataFile));
    skip = header.voxOffset;
  }
  const std::string shape = concat("the header's ", dims[0], "x", dims[1], "x", dims[2], " ",
                                   sampleTypeName(sample.type), frames > 1 ? concat(" frame ", frame) : "");
  stream->skip(skip + std::uint64_t(frame) * frameBytes, shape);
  readVoxels(*stream, layout, volume, shape);
  stream->finish();

  const NiftiGeometry geometry = niftiGeometry(header);
  glm::dvec3 spacing;
  glm::dmat3 direction;
  for (int axis = 0; axis < 3; ++axis) {
    spacing[axis] = glm::length(geometry.matrix[axis]);
    if (!(spacing[axis] > 0.0) || !std::isfinite(spacing[axis])) {
      fail(where, "the ", geometry.source, " gives axis ", axis, " a length of ", spacing[axis],
           " (a degenerate transform)");
    }
    direction[axis] = geometry.matrix[axis] / spacing[axis];
  }
  volume.spacing = spacing;
  volume.direction = direction;
  volume.origin = geometry.centre0 - geometry.matrix * glm::dvec3(0.5);

  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = header.version == 1 ? "NIfTI-1" : "NIfTI-2";
  loaded.info.fileType = std::string(sampleTypeName(sample.type));
  loaded.info.components = frames > 1 ? int(std::min<std::int64_t>(frames, 1 << 30)) : sample.components;
  loaded.info.component = frames > 1 ? frame : layout.component;
  if (layout.slope != 1.0 || layout.intercept != 0.0) loaded.info.rescale = glm::dvec2(layout.slope, layout.intercept);
  loaded.info.notes.push_back("geometry from the " + geometry.source);
  // Either code names a patient-based space (scanner, aligned, Talairach, MNI); pixdim alone
  // (both 0) is the old Analyze convention with no orientation.
  loaded.info.patientFrame = header.sformCode > 0 || header.qformCode > 0;
  const glm::dmat3 a = loaded.volume.direction;
  const double shear =
      std::max({std::abs(glm::dot(a[0], a[1])), std::abs(glm::dot(a[0], a[2])), std::abs(glm::dot(a[1], a[2]))});
  if (shear > 1e-4)
    loaded.info.notes.push_back(
        concat("the axes are not orthogonal (sheared, e.g. gantry tilt; max |cos| ", shear, ")"));
  return loaded;
}

}  // namespace voltra::io
