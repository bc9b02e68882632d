#include "io/itk_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include <malloc.h>

#include <itkGDCMImageIO.h>
#include <itkMINCImageIO.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkTIFFImageIO.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/byte_stream.hpp"
#include "io/dicom_check.hpp"
#include "io/dicom_frames.hpp"
#include "io/itk_common.hpp"
#include "io/nrrd_check.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

const char* formatName(ItkFormat format) {
  switch (format) {
    case ItkFormat::kNrrd: return "NRRD";
    case ItkFormat::kMetaImage: return "MetaImage";
    case ItkFormat::kTiff: return "TIFF";
    case ItkFormat::kDicomFile: return "DICOM";
    case ItkFormat::kMinc: return "MINC";
  }
  return "?";
}

itk::ImageIOBase::Pointer createIo(ItkFormat format) {
  switch (format) {
    case ItkFormat::kNrrd: return itk::NrrdImageIO::New().GetPointer();
    case ItkFormat::kMetaImage: return itk::MetaImageIO::New().GetPointer();
    case ItkFormat::kTiff: return itk::TIFFImageIO::New().GetPointer();
    case ItkFormat::kDicomFile: return itk::GDCMImageIO::New().GetPointer();
    case ItkFormat::kMinc: return itk::MINCImageIO::New().GetPointer();
  }
  return nullptr;
}

// Per-frame rescales that differ are applied frame by frame; info shows the first and says so.
void describeRescale(const DicomFrameLayout& frames, VolumeInfo& info) {
  if (frames.identity()) return;
  info.rescale = frames.rescale.front();
  info.rescaleSource = frames.rescaleSource;
  if (frames.uniform()) return;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const glm::dvec2 r : frames.rescale) {
    lo = glm::min(lo, r);
    hi = glm::max(hi, r);
  }
  info.notes.push_back(concat("the rescale differs between frames (slope ", lo.x, " .. ", hi.x, ", intercept ", lo.y,
                              " .. ", hi.y, "); each frame is rescaled by its own"));
}

std::string metaString(const itk::ImageIOBase& io, const std::string& key) {
  std::string value;
  itk::ExposeMetaData<std::string>(io.GetMetaDataDictionary(), key, value);
  const auto last = value.find_last_not_of(' ');
  return last == std::string::npos ? std::string() : value.substr(0, last + 1);
}

// A compressed RT Dose is decoded by GDCM, which under ITK takes the slope from Rescale Slope
// only and so leaves Dose Grid Scaling (3004,000E) unapplied: scaled here into a float32 copy.
void applyDoseGridScaling(const itk::ImageIOBase& io, Volume& volume, VolumeInfo& info) {
  const std::string text = metaString(io, "3004|000e");
  double scaling = 0.0;
  const auto start = text.find_first_not_of(' ');
  if (start == std::string::npos) return;
  const auto [end, ec] = std::from_chars(text.data() + start, text.data() + text.size(), scaling);
  if (ec != std::errc() || !std::isfinite(scaling) || scaling == 1.0) return;
  Volume scaled(volume.dims(), VoxelType::kFloat32);
  float* out = scaled.as<float>().data();
  for (std::size_t i = 0; i < volume.voxelCount(); ++i) out[i] = float(volume.rawValue(i) * scaling);
  scaled.spacing = volume.spacing;
  scaled.origin = volume.origin;
  scaled.direction = volume.direction;
  volume = std::move(scaled);
  info.rescale = glm::dvec2(scaling, 0.0);
  info.rescaleSource = "Dose Grid Scaling";
}

// Where a MetaImage's voxels are: the file and the byte they start at.
struct MetaData {
  std::filesystem::path file;
  std::uint64_t offset = 0;
  bool compressed = false;
};

// ElementDataFile is the header's last line; LOCAL data starts right after it.
std::uint64_t localDataOffset(const std::filesystem::path& header) {
  std::ifstream in(header, std::ios::binary);
  std::string line;
  std::uint64_t offset = 0;
  while (std::getline(in, line)) {
    offset += line.size() + 1;
    if (line.find("ElementDataFile") != std::string::npos) return offset;
    if (offset > (1u << 20)) break;
  }
  fail("MetaImage ", quoted(header), ": no ElementDataFile line in the header");
}

std::optional<MetaData> metaDataLocation(itk::MetaImageIO& io, const std::filesystem::path& header,
                                         std::uint64_t needed) {
  MetaImage* meta = io.GetMetaImagePointer();
  const std::string name = meta->ElementDataFileName();
  MetaData data;
  data.compressed = meta->CompressedData();
  if (name == "LOCAL" || name == "Local" || name == "local") {
    data.file = header;
    data.offset = localDataOffset(header);
    return data;
  }
  // LIST and printf-style patterns name one file per slice: left to MetaIO.
  if (name.empty() || name.rfind("LIST", 0) == 0 || name.find('%') != std::string::npos) return std::nullopt;
  data.file = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : header.parent_path() / name;
  requireFile(data.file, concat("data file (ElementDataFile of ", quoted(header), ")"));
  const int headerSize = meta->HeaderSize();
  if (headerSize > 0) {
    data.offset = std::uint64_t(headerSize);
  } else if (headerSize == -1 && !data.compressed) {
    const std::uint64_t size = fileSize(data.file);  // -1: the voxels are the file's last bytes
    if (size < needed)
      fail("MetaImage data file ", quoted(data.file), " has ", size, " bytes, but the header needs ", needed);
    data.offset = size - needed;
  }
  return data;
}

LoadedVolume readItk(const std::filesystem::path& file, ItkFormat format, const ReadOptions& options) {
  itkio::silenceOutputWindow();
  itkio::CerrCapture capture;
  std::optional<itkio::StderrCapture> stdioCapture;
  if (format == ItkFormat::kMinc) stdioCapture.emplace();
  const std::string name = formatName(format);
  itk::ImageIOBase::Pointer io = createIo(format);
  if (auto* gdcm = dynamic_cast<itk::GDCMImageIO*>(io.GetPointer())) gdcm->LoadPrivateTagsOff();
  io->SetFileName(file.string());
  if (!io->CanReadFile(file.string().c_str())) fail("volume file ", quoted(file), " is not a readable ", name, " file");
  // Uncompressed grey DICOM: voltra reads the pixels (dicom_frames.hpp); ITK the geometry.
  std::optional<DicomFrameLayout> frames;
  if (format == ItkFormat::kDicomFile) frames = dicomFrameLayout(file);
  io->ReadImageInformation();
#ifdef __GLIBC__
  // GDCM read every pixel for that header pass and freed them into the heap, where glibc
  // keeps them (its trim threshold has grown): handed back, they do not add to the peak of
  // the load, which then holds the volume and one frame (1.2x the volume, not 1.7x).
  if (frames) malloc_trim(0);
#endif
  const unsigned dimensions = io->GetNumberOfDimensions();
  if (dimensions < 2 || dimensions > 4)
    fail(name, " file ", quoted(file), " has ", dimensions, " dimensions; voltra reads 2-D and 3-D images");
  if (dimensions == 4 && io->GetDimensions(3) > 1) {
    fail(name, " file ", quoted(file), " is 4-D with ", io->GetDimensions(3),
         " frames; voltra reads one 3-D volume (extract a frame first)");
  }
  const auto dims = itkio::dimsOf(*io);
  if (frames && (dims[0] != frames->columns || dims[1] != frames->rows || dims[2] != frames->frames ||
                 io->GetNumberOfComponents() != 1)) {
    frames.reset();  // GDCM sees another image than the header says: its decoders decide
  }
  const auto sample = frames ? std::optional(frames->stored) : itkio::sampleTypeOf(io->GetComponentType());
  if (!sample) {
    fail(name, " file ", quoted(file), ": voxel type ",
         itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()),
         " is not supported (uint8, int8, uint16, int16, uint32, int32, float32, float64 are)");
  }
  SampleLayout layout{.type = *sample, .components = int(io->GetNumberOfComponents())};
  layout.component = pickComponent(file, layout.components, options);
  const VoxelType target = frames ? frames->storage() : storageType(*sample);
  const std::uint64_t needed = checkVolumeSize(file, dims, layout.voxelBytes());

  std::optional<MetaData> metaData;
  if (format == ItkFormat::kMetaImage) metaData = metaDataLocation(static_cast<itk::MetaImageIO&>(*io), file, needed);
  if (format == ItkFormat::kNrrd) checkNrrdCompressedData(file, needed);
  if (format == ItkFormat::kDicomFile && !frames) checkDicomPixelData(file);

  const bool inPlace = convertibleInPlace(layout, target);
  const bool libraryReads = !metaData && !frames;
  const std::uint64_t frameBytes = needed / std::uint64_t(dims[2]);
  Volume volume = allocateVolume(file, dims, target,
                                 frames         ? frameBytes
                                 : libraryReads ? (inPlace ? 0 : needed)
                                                : readVoxelsScratchBytes(layout, target, needed));
  if (frames) {
    readDicomFrames(file, *frames, volume);
  } else if (metaData) {
    layout.swapBytes = io->GetByteOrder() == itk::IOByteOrderEnum::BigEndian && sampleSize(*sample) > 1;
    auto stream = openByteStream(metaData->file, metaData->offset, metaData->compressed);
    readVoxels(*stream, layout, volume,
               concat("the header's ", dims[0], "x", dims[1], "x", dims[2], " ", sampleTypeName(*sample)));
  } else {
    itk::ImageIORegion region(dimensions);
    for (unsigned axis = 0; axis < dimensions; ++axis) {
      region.SetIndex(axis, 0);
      region.SetSize(axis, io->GetDimensions(axis));
    }
    io->SetIORegion(region);
    if (std::uint64_t(io->GetImageSizeInBytes()) != needed)
      fail("internal: ITK expects ", io->GetImageSizeInBytes(), " bytes, voltra ", needed);
    if (inPlace) {
      io->Read(volume.bytes().data());
      convertInPlace(layout, volume);
    } else {
      std::vector<std::byte> buffer(needed);
      io->Read(buffer.data());
      convertSamples(buffer, layout, volume, 0);
    }
  }
  itkio::setGeometry(volume, *io);
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = name;
  loaded.info.fileType = std::string(sampleTypeName(*sample));
  loaded.info.components = layout.components;
  loaded.info.component = layout.component;
  if (format == ItkFormat::kNrrd) {
    // A `space` of right-anterior-superior, left-anterior-superior or left-posterior-superior
    // (and their -time forms) is a patient frame, which ITK's reader maps to LPS; scanner-xyz,
    // 3D-right-handed and no space at all are plain axes.
    loaded.info.patientFrame = metaString(*io, "NRRD_space").find("superior") != std::string::npos;
  }
  if (format == ItkFormat::kDicomFile) {
    loaded.info.patientFrame = true;
    auto& gdcm = static_cast<itk::GDCMImageIO&>(*io);
    loaded.info.modality = metaString(*io, "0008|0060");
    if (frames) {
      describeRescale(*frames, loaded.info);
    } else if (gdcm.GetRescaleSlope() != 1.0 || gdcm.GetRescaleIntercept() != 0.0) {
      loaded.info.rescale = glm::dvec2(gdcm.GetRescaleSlope(), gdcm.GetRescaleIntercept());
      loaded.info.rescaleSource = "Rescale Slope/Intercept";
    }
    const std::string sopClass = metaString(*io, "0008|0016");
    if (sopClass == "1.2.840.10008.5.1.4.1.1.4.1" || sopClass == "1.2.840.10008.5.1.4.1.1.2.1") {
      loaded.info.format = "DICOM (enhanced multi-frame)";
    }
    if (sopClass == "1.2.840.10008.5.1.4.1.1.481.2") {
      loaded.info.format = "DICOM (RT Dose)";
      if (!frames && !loaded.info.rescale) applyDoseGridScaling(*io, loaded.volume, loaded.info);
    }
  }
  if (format == ItkFormat::kMinc) {
    // MINC's world is RAS and ITK 5.2 hands it over unconverted; voltra's frame is LPS.
    for (int axis = 0; axis < 3; ++axis) {
      loaded.volume.direction[axis].x = -loaded.volume.direction[axis].x;
      loaded.volume.direction[axis].y = -loaded.volume.direction[axis].y;
    }
    loaded.volume.origin.x = -loaded.volume.origin.x;
    loaded.volume.origin.y = -loaded.volume.origin.y;
    loaded.info.patientFrame = true;
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    loaded.info.format = std::string_view(magic, 4) == "\x89HDF" ? "MINC2" : "MINC1";
  }
  if (format == ItkFormat::kMetaImage) {
    const auto modality = static_cast<itk::MetaImageIO&>(*io).GetMetaImagePointer()->Modality();
    if (modality == MET_MOD_CT) loaded.info.modality = "CT";
    if (modality == MET_MOD_MR) loaded.info.modality = "MR";
    // AnatomicalOrientation (e.g. RAI) marks patient axes; "???" when absent.
    const char* orientation = static_cast<itk::MetaImageIO&>(*io).GetMetaImagePointer()->AnatomicalOrientationAcronym();
    loaded.info.patientFrame =
        orientation != nullptr && orientation[0] != '\0' && std::string(orientation).find('?') == std::string::npos;
  }
  return loaded;
}

}  // namespace

LoadedVolume readWithItk(const std::filesystem::path& file, ItkFormat format, const ReadOptions& options) {
  requireFile(file);
  try {
    return readItk(file, format, options);
  } catch (const itk::ExceptionObject& error) {
    const std::string what = itkio::describe(error);
    // libminc2 says no more than that it could not open a file that exists.
    if (format == ItkFormat::kMinc && what.rfind("Could not open file", 0) == 0)
      fail("MINC file ", quoted(file), " cannot be opened by libminc2 (not MINC, or truncated or corrupt)");
    fail(formatName(format), " file ", quoted(file), ": ", what);
  } catch (const std::bad_alloc&) {
    fail(formatName(format), " file ", quoted(file),
         ": the header asks for more memory than there is (corrupt dimensions?)");
  } catch (const std::length_error&) {
    fail(formatName(format), " file ", quoted(file), ": the header gives impossible sizes (corrupt dimensions?)");
  }
}

}  // namespace voltra::io
