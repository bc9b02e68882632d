#include "io/dicom_series.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/dicom_check.hpp"
#include "io/itk_common.hpp"
#include "io/itk_reader.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

struct Slice {
  std::string file;
  itk::GDCMImageIO::Pointer io;
  glm::dvec3 position{0.0};  // Image Position (Patient): centre of the first pixel
  double along = 0.0;        // position along the slice normal
};

std::string tag(const itk::ImageIOBase& io, const std::string& key) {
  std::string value;
  itk::ExposeMetaData<std::string>(io.GetMetaDataDictionary(), key, value);
  while (!value.empty() && (value.back() == ' ' || value.back() == '\0')) value.pop_back();
  return value;
}

glm::dvec3 column(const itk::ImageIOBase& io, unsigned axis) {
  const auto d = io.GetDirection(axis);
  return {d.size() > 0 ? d[0] : 0.0, d.size() > 1 ? d[1] : 0.0, d.size() > 2 ? d[2] : 0.0};
}

// GDCM widens rescaled pixels to a type that holds any stored value (int32 for int16 with an
// intercept). Bits Stored tells the real range: a 12-bit CT in HU fits int16, half the
// memory of float32. Integer slope and intercept only; anything else stays as GDCM says.
VoxelType seriesStorage(const itk::GDCMImageIO& io, SampleType sample) {
  const VoxelType wide = storageType(sample);
  if (sample != SampleType::kInt32 && sample != SampleType::kUint32) return wide;
  const double slope = io.GetRescaleSlope(), intercept = io.GetRescaleIntercept();
  const int bits = std::atoi(tag(io, "0028|0101").c_str());
  const bool isSigned = tag(io, "0028|0103") == "1";
  if (bits < 1 || bits > 16 || slope != std::floor(slope) || intercept != std::floor(intercept)) return wide;
  const double lo = isSigned ? -std::ldexp(1.0, bits - 1) : 0.0;
  const double hi = isSigned ? std::ldexp(1.0, bits - 1) - 1.0 : std::ldexp(1.0, bits) - 1.0;
  const double a = lo * slope + intercept, b = hi * slope + intercept;
  if (std::min(a, b) >= -32768.0 && std::max(a, b) <= 32767.0) return VoxelType::kInt16;
  if (std::min(a, b) >= 0.0 && std::max(a, b) <= 65535.0) return VoxelType::kUint16;
  return wide;
}

LoadedVolume readSeries(const std::filesystem::path& directory, const ReadOptions& options) {
  itkio::silenceOutputWindow();
  itkio::CerrCapture capture;
  const std::string where = concat("DICOM folder ", quoted(directory), ": ");
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(false);
  names->SetDirectory(directory.string());
  const std::vector<std::string> uids = names->GetSeriesUIDs();
  if (uids.empty()) fail(where, "no DICOM images in it (an empty or non-DICOM folder)");
  if (uids.size() > 1) {
    std::string list;
    for (const std::string& uid : uids)
      list += concat(list.empty() ? "" : ", ", uid, " (", names->GetFileNames(uid).size(), " files)");
    fail(where, "it mixes ", uids.size(), " series: ", list, "; voltra reads one series per folder");
  }
  const std::vector<std::string> files = names->GetFileNames(uids.front());
  if (files.empty()) fail(where, "no readable slices in series ", uids.front());
  // A folder holding one file (an RT Dose, an Enhanced MR) is that file: its frames and
  // their rescales are read as when it is opened alone.
  if (files.size() == 1) return readWithItk(files.front(), ItkFormat::kDicomFile, options);

  std::vector<Slice> slices;
  for (const std::string& file : files) {
    checkDicomPixelData(file);
    Slice slice{file, itk::GDCMImageIO::New()};
    slice.io->LoadPrivateTagsOff();
    slice.io->SetFileName(file);
    try {
      slice.io->ReadImageInformation();
    } catch (const itk::ExceptionObject& error) {
      fail("DICOM file ", quoted(file), ": ", itkio::describe(error));
    }
    slices.push_back(std::move(slice));
  }
  const itk::GDCMImageIO& first = *slices.front().io;
  const auto firstDims = itkio::dimsOf(first);
  if (slices.size() > 1 && firstDims[2] > 1)
    fail(where, "multi-frame files in a series are not supported; open each file alone");
  const glm::dvec3 row = column(first, 0), col = column(first, 1);
  const glm::dvec3 normal = glm::normalize(glm::cross(row, col));
  for (Slice& slice : slices) {
    const auto& io = *slice.io;
    const auto dims = itkio::dimsOf(io);
    if (dims[0] != firstDims[0] || dims[1] != firstDims[1] || dims[2] != firstDims[2]) {
      fail(where, "slice ", quoted(slice.file), " is ", dims[0], "x", dims[1], ", but ", quoted(slices.front().file),
           " is ", firstDims[0], "x", firstDims[1]);
    }
    if (glm::length(column(io, 0) - row) > 1e-4 || glm::length(column(io, 1) - col) > 1e-4) {
      fail(where, "slice ", quoted(slice.file), " has another orientation than ", quoted(slices.front().file));
    }
    if (io.GetComponentType() != first.GetComponentType() ||
        io.GetNumberOfComponents() != first.GetNumberOfComponents()) {
      fail(where, "slice ", quoted(slice.file), " stores another pixel type than ", quoted(slices.front().file));
    }
    slice.position = {io.GetOrigin(0), io.GetOrigin(1), io.GetDimensions(2) ? io.GetOrigin(2) : 0.0};
    slice.along = glm::dot(slice.position, normal);
  }
  std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });
  std::vector<double> gaps;
  for (std::size_t i = 1; i < slices.size(); ++i) {
    gaps.push_back(slices[i].along - slices[i - 1].along);
    if (gaps.back() < 1e-4) {
      fail(where, "slices ", quoted(slices[i - 1].file), " and ", quoted(slices[i].file),
           " are at the same position (two acquisitions in one series?)");
    }
  }

  const auto sample = itkio::sampleTypeOf(first.GetComponentType());
  if (!sample)
    fail(where, "pixel type ", itk::ImageIOBase::GetComponentTypeAsString(first.GetComponentType()),
         " is not supported");
  SampleLayout layout{.type = *sample, .components = int(first.GetNumberOfComponents())};
  layout.component = pickComponent(directory, layout.components, options, "colour components per pixel");
  const std::array<std::int64_t, 3> dims{firstDims[0], firstDims[1], std::int64_t(slices.size()) * firstDims[2]};
  const VoxelType target = seriesStorage(first, *sample);
  const std::uint64_t sliceBytes = std::uint64_t(dims[0]) * std::uint64_t(dims[1]) * firstDims[2] * layout.voxelBytes();
  Volume volume = allocateVolume(directory, dims, target, sliceBytes);
  const bool direct = layout.components == 1 && sameRepresentation(*sample, target);
  std::vector<std::byte> buffer(direct ? 0 : sliceBytes);
  const std::size_t sliceVoxels = std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(firstDims[2]);
  for (std::size_t k = 0; k < slices.size(); ++k) {
    auto& io = *slices[k].io;
    itk::ImageIORegion region(io.GetNumberOfDimensions());
    for (unsigned axis = 0; axis < io.GetNumberOfDimensions(); ++axis) {
      region.SetIndex(axis, 0);
      region.SetSize(axis, io.GetDimensions(axis));
    }
    io.SetIORegion(region);
    if (std::uint64_t(io.GetImageSizeInBytes()) != sliceBytes)
      fail("DICOM file ", quoted(slices[k].file), ": unexpected pixel data size");
    try {
      if (direct) {
        io.Read(volume.bytes().data() + k * sliceVoxels * voxelSize(target));
      } else {
        io.Read(buffer.data());
        convertSamples(buffer, layout, volume, k * sliceVoxels);
      }
    } catch (const itk::ExceptionObject& error) {
      fail("DICOM file ", quoted(slices[k].file), ": ", itkio::describe(error));
    }
  }

  // Geometry: in-plane from the first slice; the slice axis from first to last position,
  // which keeps a gantry tilt (the axis is then not the normal: a sheared volume).
  glm::dvec3 spacing(first.GetSpacing(0), first.GetSpacing(1), 1.0);
  glm::dvec3 axis = normal;
  if (slices.size() > 1) {
    const glm::dvec3 span = slices.back().position - slices.front().position;
    spacing.z = glm::length(span) / double(slices.size() - 1);
    axis = span / glm::length(span);
    const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
    const double mean = (slices.back().along - slices.front().along) / double(gaps.size());
    if (*hi - *lo > 0.01 * mean) {
      log::warning(where, "slice gaps vary from ", *lo, " to ", *hi, " mm; the volume assumes even spacing (",
                   spacing.z, ")");
    }
  } else {
    const std::string thickness = tag(first, "0018|0050");
    if (!thickness.empty()) spacing.z = std::max(1e-6, std::atof(thickness.c_str()));
  }
  volume.spacing = spacing;
  volume.direction = glm::dmat3(row, col, axis);
  volume.origin = slices.front().position - volume.direction * (0.5 * spacing);
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = "DICOM series";
  loaded.info.fileType = std::string(sampleTypeName(*sample));
  loaded.info.components = layout.components;
  loaded.info.component = layout.component;
  loaded.info.files = slices.size();
  loaded.info.patientFrame = true;  // Image Position/Orientation (Patient) are LPS
  loaded.info.modality = tag(first, "0008|0060");
  if (first.GetRescaleSlope() != 1.0 || first.GetRescaleIntercept() != 0.0) {
    loaded.info.rescale = glm::dvec2(first.GetRescaleSlope(), first.GetRescaleIntercept());
  }
  if (std::abs(glm::dot(axis, normal)) < 1.0 - 1e-6)
    loaded.info.notes.push_back("the slice axis is tilted (gantry tilt): a sheared volume");
  return loaded;
}

// A UID under the 2.25 root: "2.25." + a random number below 2^128 in decimal (DICOM
// PS3.5 B.2); 38 random digits stay below 10^38 < 2^128.
std::string uid() {
  static std::mt19937_64 random{std::random_device{}()};
  std::string digits = "2.25.";
  digits += char('1' + random() % 9);
  for (int i = 1; i < 38; ++i) digits += char('0' + random() % 10);
  return digits;
}

template <typename T>
void writeSlices(const Volume& volume, const std::filesystem::path& directory, const DicomSeriesOptions& options) {
  // One 3-D image of one slice per file: its origin and direction are the slice's
  // position and orientation in 3-D, which GDCM writes as (0020,0032) and (0020,0037).
  using Image = itk::Image<T, 3>;
  const glm::ivec3 dims = volume.dims();
  const std::string series = options.seriesUid.empty() ? uid() : options.seriesUid;
  const std::string study = uid(), frame = uid();
  const glm::dmat3 d = volume.direction;
  const glm::dvec3 centre0 = volume.origin + d * (0.5 * volume.spacing);
  const auto values = volume.as<T>();
  typename Image::DirectionType direction;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) direction(r, c) = d[c][r];
  }
  for (int z = 0; z < dims.z; ++z) {
    auto image = Image::New();
    typename Image::RegionType region;
    region.SetSize({{std::size_t(dims.x), std::size_t(dims.y), 1}});
    image->SetRegions(region);
    image->Allocate();
    typename Image::SpacingType spacing;
    typename Image::PointType origin;
    const glm::dvec3 position = centre0 + d[2] * (z * volume.spacing.z);
    for (int i = 0; i < 3; ++i) {
      spacing[i] = volume.spacing[i];
      origin[i] = position[i];
    }
    image->SetSpacing(spacing);
    image->SetOrigin(origin);
    image->SetDirection(direction);
    std::copy_n(values.data() + std::size_t(z) * dims.x * dims.y, std::size_t(dims.x) * dims.y,
                image->GetBufferPointer());
    auto io = itk::GDCMImageIO::New();
    io->KeepOriginalUIDOn();
    // The writer hands the image's dictionary to the ImageIO: the tags go on the image.
    itk::MetaDataDictionary& dictionary = image->GetMetaDataDictionary();
    auto set = [&](const char* key, const std::string& value) {
      itk::EncapsulateMetaData<std::string>(dictionary, key, value);
    };
    set("0008|0060", options.modality);
    set("0008|0016", options.modality == "CT" ? "1.2.840.10008.5.1.4.1.1.2" : "1.2.840.10008.5.1.4.1.1.4");
    set("0008|0018", uid());
    set("0020|000d", study);
    set("0020|000e", series);
    set("0020|0052", frame);
    set("0020|0013", std::to_string(z + 1));
    set("0018|0050", concat(volume.spacing.z));
    set("0028|1052", concat(options.intercept));
    set("0028|1053", concat(options.slope));
    set("0028|1054", options.modality == "CT" ? "HU" : "US");
    const std::filesystem::path name =
        directory /
        (options.fileNames.empty()
             ? concat("slice", std::string(4 - std::min<std::size_t>(4, std::to_string(z).size()), '0'), z, ".dcm")
             : options.fileNames.at(std::size_t(z)));
    auto writer = itk::ImageFileWriter<Image>::New();
    writer->SetInput(image);
    writer->SetImageIO(io);
    writer->SetFileName(name.string());
    writer->Update();
  }
}

}  // namespace

bool looksLikeDicomDirectory(const std::filesystem::path& directory) {
  std::error_code ec;
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".dcm" || ext == ".ima" || ext == ".dicom") return true;
    std::ifstream in(entry.path(), std::ios::binary);
    char magic[132] = {};
    in.read(magic, 132);
    if (in.gcount() == 132 && std::string_view(magic + 128, 4) == "DICM") return true;
    if (++checked >= 16) break;  // a folder of other files: no need to open them all
  }
  return false;
}

LoadedVolume readDicomSeries(const std::filesystem::path& directory, const ReadOptions& options) {
  try {
    return readSeries(directory, options);
  } catch (const itk::ExceptionObject& error) {
    fail("DICOM folder ", quoted(directory), ": ", itkio::describe(error));
  } catch (const std::bad_alloc&) {
    fail("DICOM folder ", quoted(directory), ": out of memory (corrupt image sizes?)");
  }
}

void writeDicomSeries(const Volume& volume, const std::filesystem::path& directory, const DicomSeriesOptions& options) {
  if (!options.fileNames.empty() && options.fileNames.size() != std::size_t(volume.dims().z)) {
    fail("writeDicomSeries: ", options.fileNames.size(), " file names for ", volume.dims().z, " slices");
  }
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) fail("cannot create DICOM folder ", quoted(directory), ": ", ec.message());
  itkio::silenceOutputWindow();
  itkio::CerrCapture capture;
  try {
    switch (volume.type()) {
      case VoxelType::kInt16: writeSlices<int16_t>(volume, directory, options); break;
      case VoxelType::kUint16: writeSlices<uint16_t>(volume, directory, options); break;
      default: fail("writeDicomSeries: only int16 and uint16 volumes, not ", voxelTypeName(volume.type()));
    }
  } catch (const itk::ExceptionObject& error) {
    fail("cannot write DICOM series to ", quoted(directory), ": ", itkio::describe(error));
  }
}

}  // namespace voltra::io
