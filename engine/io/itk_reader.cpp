#include "io/itk_reader.hpp"

#include <algorithm>
#include <fstream>

#include <itkGDCMImageIO.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkTIFFImageIO.h>
#include <itkVTKImageIO.h>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/byte_stream.hpp"
#include "io/dicom_check.hpp"
#include "io/itk_common.hpp"
#include "io/nrrd_check.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

const char* formatName(ItkFormat format) {
  switch (format) {
    case ItkFormat::kNrrd: return "NRRD";
    case ItkFormat::kMetaImage: return "MetaImage";
    case ItkFormat::kVtkLegacy: return "VTK legacy";
    case ItkFormat::kTiff: return "TIFF";
    case ItkFormat::kDicomFile: return "DICOM";
  }
  return "?";
}

itk::ImageIOBase::Pointer createIo(ItkFormat format) {
  switch (format) {
    case ItkFormat::kNrrd: return itk::NrrdImageIO::New().GetPointer();
    case ItkFormat::kMetaImage: return itk::MetaImageIO::New().GetPointer();
    case ItkFormat::kVtkLegacy: return itk::VTKImageIO::New().GetPointer();
    case ItkFormat::kTiff: return itk::TIFFImageIO::New().GetPointer();
    case ItkFormat::kDicomFile: return itk::GDCMImageIO::New().GetPointer();
  }
  return nullptr;
}

std::string metaString(const itk::ImageIOBase& io, const std::string& key) {
  std::string value;
  itk::ExposeMetaData<std::string>(io.GetMetaDataDictionary(), key, value);
  const auto last = value.find_last_not_of(' ');
  return last == std::string::npos ? std::string() : value.substr(0, last + 1);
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

// The voxel bytes of a binary legacy VTK file follow its header; ITK does not check that
// they are all there.
void checkVtkSize(itk::VTKImageIO& io, const std::filesystem::path& file, std::uint64_t needed) {
  if (io.GetFileType() != itk::IOFileEnum::Binary) return;
  const std::uint64_t header = io.GetHeaderSize();
  const std::uint64_t size = fileSize(file);
  if (size < header + needed) {
    fail("VTK file ", quoted(file), " has ", size - std::min<std::uint64_t>(size, header),
         " bytes of voxels after its header, but ", "its DIMENSIONS need ", needed,
         " (the file is truncated or its header is wrong)");
  }
}

LoadedVolume readItk(const std::filesystem::path& file, ItkFormat format, const ReadOptions& options) {
  itkio::silenceOutputWindow();
  itkio::CerrCapture capture;
  const std::string name = formatName(format);
  itk::ImageIOBase::Pointer io = createIo(format);
  if (auto* gdcm = dynamic_cast<itk::GDCMImageIO*>(io.GetPointer())) gdcm->LoadPrivateTagsOff();
  io->SetFileName(file.string());
  if (!io->CanReadFile(file.string().c_str())) fail("volume file ", quoted(file), " is not a readable ", name, " file");
  io->ReadImageInformation();
  const unsigned dimensions = io->GetNumberOfDimensions();
  if (dimensions < 2 || dimensions > 4)
    fail(name, " file ", quoted(file), " has ", dimensions, " dimensions; voltra reads 2-D and 3-D images");
  if (dimensions == 4 && io->GetDimensions(3) > 1) {
    fail(name, " file ", quoted(file), " is 4-D with ", io->GetDimensions(3),
         " frames; voltra reads one 3-D volume (extract a frame first)");
  }
  const auto sample = itkio::sampleTypeOf(io->GetComponentType());
  if (!sample) {
    fail(name, " file ", quoted(file), ": voxel type ",
         itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()),
         " is not supported (uint8, int8, uint16, int16, uint32, int32, float32, float64 are)");
  }
  SampleLayout layout{.type = *sample, .components = int(io->GetNumberOfComponents())};
  layout.component = pickComponent(file, layout.components, options);
  const auto dims = itkio::dimsOf(*io);
  const VoxelType target = storageType(*sample);
  const std::uint64_t needed = checkVolumeSize(file, dims, layout.voxelBytes());

  std::optional<MetaData> metaData;
  if (format == ItkFormat::kMetaImage) metaData = metaDataLocation(static_cast<itk::MetaImageIO&>(*io), file, needed);
  if (format == ItkFormat::kVtkLegacy) checkVtkSize(static_cast<itk::VTKImageIO&>(*io), file, needed);
  if (format == ItkFormat::kNrrd) checkNrrdCompressedData(file, needed);
  if (format == ItkFormat::kDicomFile) checkDicomPixelData(file);

  const bool inPlace = convertibleInPlace(layout, target);
  const bool libraryReads = !metaData;
  Volume volume = allocateVolume(
      file, dims, target, libraryReads ? (inPlace ? 0 : needed) : readVoxelsScratchBytes(layout, target, needed));
  if (metaData) {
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
    if (gdcm.GetRescaleSlope() != 1.0 || gdcm.GetRescaleIntercept() != 0.0) {
      loaded.info.rescale = glm::dvec2(gdcm.GetRescaleSlope(), gdcm.GetRescaleIntercept());
    }
    const std::string sopClass = metaString(*io, "0008|0016");
    if (sopClass == "1.2.840.10008.5.1.4.1.1.4.1" || sopClass == "1.2.840.10008.5.1.4.1.1.2.1") {
      loaded.info.format = "DICOM (enhanced multi-frame)";
    }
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
    fail(formatName(format), " file ", quoted(file), ": ", itkio::describe(error));
  } catch (const std::bad_alloc&) {
    fail(formatName(format), " file ", quoted(file),
         ": the header asks for more memory than there is (corrupt dimensions?)");
  } catch (const std::length_error&) {
    fail(formatName(format), " file ", quoted(file), ": the header gives impossible sizes (corrupt dimensions?)");
  }
}

}  // namespace voltra::io
