#include "io/image_stack_reader.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "core/error.hpp"
#include "io/sample_type.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

bool isImageName(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".tif", ".tiff", ".png", ".jpg", ".jpeg", ".exr", ".bmp", ".pgm", ".ppm", ".tga", ".dpx"}) {
    if (ext == known) return true;
  }
  return false;
}

std::vector<std::filesystem::path> imageFiles(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.is_regular_file(ec) && isImageName(entry.path()) && entry.path().filename().string().front() != '.') {
      files.push_back(entry.path());
    }
  }
  return files;
}

// Natural order: digit runs compare as numbers, so slice2 < slice10.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
      std::string_view na(a.data() + i, ei - i), nb(b.data() + j, ej - j);
      while (na.size() > 1 && na.front() == '0') na.remove_prefix(1);
      while (nb.size() > 1 && nb.front() == '0') nb.remove_prefix(1);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei, j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::optional<SampleType> sampleOf(OIIO::TypeDesc type) {
  switch (type.basetype) {
    case OIIO::TypeDesc::UINT8: return SampleType::kUint8;
    case OIIO::TypeDesc::INT8: return SampleType::kInt8;
    case OIIO::TypeDesc::UINT16: return SampleType::kUint16;
    case OIIO::TypeDesc::INT16: return SampleType::kInt16;
    case OIIO::TypeDesc::UINT32: return SampleType::kUint32;
    case OIIO::TypeDesc::INT32: return SampleType::kInt32;
    case OIIO::TypeDesc::HALF:
    case OIIO::TypeDesc::FLOAT: return SampleType::kFloat32;
    case OIIO::TypeDesc::DOUBLE: return SampleType::kFloat64;
    default: return std::nullopt;
  }
}

OIIO::TypeDesc typeDescOf(SampleType type) {
  switch (type) {
    case SampleType::kUint8: return OIIO::TypeDesc::UINT8;
    case SampleType::kInt8: return OIIO::TypeDesc::INT8;
    case SampleType::kUint16: return OIIO::TypeDesc::UINT16;
    case SampleType::kInt16: return OIIO::TypeDesc::INT16;
    case SampleType::kUint32: return OIIO::TypeDesc::UINT32;
    case SampleType::kInt32: return OIIO::TypeDesc::INT32;
    case SampleType::kFloat32: return OIIO::TypeDesc::FLOAT;
    case SampleType::kFloat64: return OIIO::TypeDesc::DOUBLE;
  }
  return OIIO::TypeDesc::UINT8;
}

}  // namespace

bool looksLikeImageStack(const std::filesystem::path& directory) { return !imageFiles(directory).empty(); }

LoadedVolume readImageStack(const std::filesystem::path& directory, const ReadOptions& options) {
  std::vector<std::filesystem::path> files = imageFiles(directory);
  const std::string where = concat("image stack ", quoted(directory), ": ");
  if (files.empty()) fail(where, "no images in it");
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return naturalLess(a.filename().string(), b.filename().string()); });
  auto open = [&](const std::filesystem::path& file) {
    auto input = OIIO::ImageInput::open(file.string());
    if (!input) fail("image ", quoted(file), " in the stack cannot be read: ", OIIO::geterror());
    return input;
  };
  // Whether the images form a stack at all comes first: a folder of unrelated pictures
  // should hear that their sizes differ, not that the first one has colour channels.
  std::vector<OIIO::ImageSpec> specs;
  for (const std::filesystem::path& file : files) specs.push_back(open(file)->spec());
  const OIIO::ImageSpec spec = specs.front();
  for (std::size_t z = 1; z < files.size(); ++z) {
    const OIIO::ImageSpec& s = specs[z];
    if (s.width != spec.width || s.height != spec.height || s.depth != spec.depth) {
      fail(where, "the images do not form a stack: their sizes differ (", quoted(files[z]), " is ", s.width, "x",
           s.height, ", ", quoted(files.front()), " is ", spec.width, "x", spec.height, ")");
    }
    if (s.nchannels != spec.nchannels || s.format != spec.format) {
      fail(where, "the images do not form a stack: their pixels differ (", quoted(files[z]), " has ", s.nchannels,
           " channels of ", s.format.c_str(), ", ", quoted(files.front()), " ", spec.nchannels, " of ",
           spec.format.c_str(), ")");
    }
  }
  if (spec.depth > 1) fail(where, quoted(files.front()), " is a 3-D image; a stack needs 2-D slices");
  const auto sample = sampleOf(spec.format);
  if (!sample) fail(where, "pixel type ", spec.format.c_str(), " of ", quoted(files.front()), " is not supported");
  const int component = pickComponent(files.front(), spec.nchannels, options, "channels");
  const std::array<std::int64_t, 3> dims{spec.width, spec.height, std::int64_t(files.size())};
  const VoxelType target = storageType(*sample);
  const std::size_t sliceVoxels = std::size_t(spec.width) * std::size_t(spec.height);
  Volume volume = allocateVolume(directory, dims, target, sliceVoxels * sampleSize(*sample));
  const bool direct = sameRepresentation(*sample, target);
  std::vector<std::byte> buffer(direct ? 0 : sliceVoxels * sampleSize(*sample));
  for (std::size_t z = 0; z < files.size(); ++z) {
    auto input = open(files[z]);
    const OIIO::ImageSpec& s = input->spec();
    // (Checked above; a file replaced since then must not overrun the slice.)
    if (s.width != spec.width || s.height != spec.height || s.nchannels != spec.nchannels || s.depth != spec.depth) {
      fail(where, quoted(files[z]), " changed while it was read");
    }
    std::byte* target_ = direct ? volume.bytes().data() + z * sliceVoxels * voxelSize(target) : buffer.data();
    if (!input->read_image(0, 0, component, component + 1, typeDescOf(*sample), target_)) {
      fail("image ", quoted(files[z]), " in the stack cannot be read: ", input->geterror());
    }
    if (!direct) convertSamples(buffer, SampleLayout{.type = *sample}, volume, z * sliceVoxels);
  }
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = "image stack";
  loaded.info.fileType = std::string(sampleTypeName(*sample));
  loaded.info.components = spec.nchannels;
  loaded.info.component = component;
  loaded.info.files = files.size();
  loaded.info.notes.push_back(
      "slices in the natural order of their names; spacing 1 unless volume.spacing says otherwise");
  return loaded;
}

}  // namespace voltra::io
