#include "io/dicom_frames.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <gdcmDataSet.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

const gdcm::Tag kPixelData(0x7fe0, 0x0010);
const char* kRtDose = "1.2.840.10008.5.1.4.1.1.481.2";

std::string text(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return {};
  const gdcm::ByteValue* value = ds.GetDataElement(tag).GetByteValue();
  if (!value || !value->GetPointer()) return {};
  std::string out(value->GetPointer(), value->GetLength());
  const auto last = out.find_last_not_of(std::string(" \0", 2));
  if (last == std::string::npos) return {};
  const auto first = out.find_first_not_of(' ');
  return out.substr(first, last - first + 1);
}

// A decimal or integer string (DS, IS), its first value; nothing when absent or not a number.
std::optional<double> number(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  const std::string value = text(ds, tag);
  const std::string first = value.substr(0, value.find('\\'));
  const auto start = first.find_first_not_of(' ');
  if (start == std::string::npos) return std::nullopt;
  double out = 0.0;
  const char* end = first.data() + first.size();
  const auto result = std::from_chars(first.data() + start, end, out);
  if (result.ec != std::errc() || !std::isfinite(out)) return std::nullopt;
  return out;
}

// An unsigned short (US) in a little-endian file.
std::optional<int> unsignedShort(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return std::nullopt;
  const gdcm::ByteValue* value = ds.GetDataElement(tag).GetByteValue();
  if (!value || value->GetLength() < 2) return std::nullopt;
  const auto* p = reinterpret_cast<const unsigned char*>(value->GetPointer());
  return int(p[0]) | (int(p[1]) << 8);
}

// The first item of a sequence element, if there is one.
const gdcm::DataSet* firstItem(const gdcm::DataSet& ds, const gdcm::Tag& tag,
                               gdcm::SmartPointer<gdcm::SequenceOfItems>& keep) {
  if (!ds.FindDataElement(tag)) return nullptr;
  keep = ds.GetDataElement(tag).GetValueAsSQ();
  if (!keep || keep->GetNumberOfItems() < 1) return nullptr;
  return &keep->GetItem(1).GetNestedDataSet();
}

// Rescale Slope and Intercept of a data set or of its Pixel Value Transformation Sequence.
std::optional<glm::dvec2> rescaleIn(const gdcm::DataSet& ds) {
  const auto slope = number(ds, gdcm::Tag(0x0028, 0x1053));
  const auto intercept = number(ds, gdcm::Tag(0x0028, 0x1052));
  if (!slope && !intercept) return std::nullopt;
  return glm::dvec2(slope.value_or(1.0), intercept.value_or(0.0));
}
std::optional<glm::dvec2> transformationIn(const gdcm::DataSet& group) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> keep;
  const gdcm::DataSet* item = firstItem(group, gdcm::Tag(0x0028, 0x9145), keep);
  return item ? rescaleIn(*item) : std::nullopt;
}

void perFrameRescale(const gdcm::DataSet& ds, DicomFrameLayout& layout) {
  layout.rescale.assign(std::size_t(layout.frames), glm::dvec2(1.0, 0.0));
  if (layout.sopClass == kRtDose || layout.modality == "RTDOSE") {
    // The stored integers times Dose Grid Scaling are the dose in Gy (or the units of
    // Dose Units); RT Dose has no Rescale Slope.
    if (const auto scaling = number(ds, gdcm::Tag(0x3004, 0x000e))) {
      layout.rescale.assign(layout.rescale.size(), glm::dvec2(*scaling, 0.0));
      layout.rescaleSource = "Dose Grid Scaling";
    }
    return;
  }
  std::optional<glm::dvec2> shared;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sharedKeep;
  if (const gdcm::DataSet* item = firstItem(ds, gdcm::Tag(0x5200, 0x9229), sharedKeep))
    shared = transformationIn(*item);
  if (!shared) shared = rescaleIn(ds);
  if (shared) {
    layout.rescale.assign(layout.rescale.size(), *shared);
    layout.rescaleSource = "Rescale Slope/Intercept";
  }
  if (!ds.FindDataElement(gdcm::Tag(0x5200, 0x9230))) return;
  const auto perFrame = ds.GetDataElement(gdcm::Tag(0x5200, 0x9230)).GetValueAsSQ();
  if (!perFrame || perFrame->GetNumberOfItems() != std::size_t(layout.frames)) return;
  for (int f = 0; f < layout.frames; ++f) {
    if (const auto own = transformationIn(perFrame->GetItem(std::size_t(f) + 1).GetNestedDataSet())) {
      layout.rescale[std::size_t(f)] = *own;
      layout.rescaleSource = "Pixel Value Transformation, per frame";
    }
  }
}

// Bits above Bits Stored may hold overlays or garbage: cleared, or for signed data the
// sign extended from the top stored bit (as GDCM does).
template <typename T>
void keepStoredBits(std::byte* data, std::size_t count, int bits) {
  using U = std::make_unsigned_t<T>;
  const U mask = U((U(1) << bits) - 1);
  for (std::size_t i = 0; i < count; ++i) {
    U value;
    std::memcpy(&value, data + i * sizeof(T), sizeof(T));
    value &= mask;
    if (std::is_signed_v<T> && (value >> (bits - 1)) & 1) value |= U(~mask);
    std::memcpy(data + i * sizeof(T), &value, sizeof(T));
  }
}

void keepStoredBits(std::byte* data, std::size_t count, SampleType type, int bits) {
  if (bits >= int(8 * sampleSize(type))) return;
  switch (type) {
    case SampleType::kUint8: return keepStoredBits<uint8_t>(data, count, bits);
    case SampleType::kInt8: return keepStoredBits<int8_t>(data, count, bits);
    case SampleType::kUint16: return keepStoredBits<uint16_t>(data, count, bits);
    case SampleType::kInt16: return keepStoredBits<int16_t>(data, count, bits);
    case SampleType::kUint32: return keepStoredBits<uint32_t>(data, count, bits);
    case SampleType::kInt32: return keepStoredBits<int32_t>(data, count, bits);
    default: return;
  }
}

// The Pixel Data element ends the header GDCM read: its tag, VR and length come just before
// `valueOffset`, explicit (12 bytes, OB or OW) or implicit (8 bytes).
std::uint64_t declaredLength(const std::filesystem::path& file, std::uint64_t valueOffset, bool explicitVr) {
  const std::uint64_t headerBytes = explicitVr ? 12 : 8;
  if (valueOffset < headerBytes) fail("DICOM file ", quoted(file), ": no pixel data element before byte ", valueOffset);
  unsigned char h[12] = {};
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(valueOffset - headerBytes));
  in.read(reinterpret_cast<char*>(h), std::streamsize(headerBytes));
  const bool tag =
      in.gcount() == std::streamsize(headerBytes) && h[0] == 0xe0 && h[1] == 0x7f && h[2] == 0x10 && h[3] == 0;
  if (!tag) fail("DICOM file ", quoted(file), ": the pixel data element is not where its header ends");
  const unsigned char* length = h + (explicitVr ? 8 : 4);
  return std::uint64_t(length[0]) | std::uint64_t(length[1]) << 8 | std::uint64_t(length[2]) << 16 |
         std::uint64_t(length[3]) << 24;
}

}  // namespace

bool DicomFrameLayout::identity() const {
  return std::all_of(rescale.begin(), rescale.end(), [](glm::dvec2 r) { return r == glm::dvec2(1.0, 0.0); });
}

bool DicomFrameLayout::uniform() const {
  return std::all_of(rescale.begin(), rescale.end(), [&](glm::dvec2 r) { return r == rescale.front(); });
}

VoxelType DicomFrameLayout::storage() const {
  if (identity()) return storageType(stored);
  const bool isSigned = stored == SampleType::kInt8 || stored == SampleType::kInt16 || stored == SampleType::kInt32;
  const double lo = isSigned ? -std::ldexp(1.0, bitsStored - 1) : 0.0;
  const double hi = isSigned ? std::ldexp(1.0, bitsStored - 1) - 1.0 : std::ldexp(1.0, bitsStored) - 1.0;
  double min = 1e300, max = -1e300;
  for (const glm::dvec2 r : rescale) {
    if (r.x != std::floor(r.x) || r.y != std::floor(r.y)) return VoxelType::kFloat32;
    min = std::min({min, lo * r.x + r.y, hi * r.x + r.y});
    max = std::max({max, lo * r.x + r.y, hi * r.x + r.y});
  }
  // Integer rescales of narrow stored values (CT in HU) keep 2 bytes per voxel.
  if (min >= -32768.0 && max <= 32767.0) return VoxelType::kInt16;
  if (min >= 0.0 && max <= 65535.0) return VoxelType::kUint16;
  return VoxelType::kFloat32;
}

std::optional<DicomFrameLayout> dicomFrameLayout(const std::filesystem::path& file) {
  gdcm::Reader reader;
  reader.SetFileName(file.string().c_str());
  // Everything but the pixels; the stream then stands at the first pixel.
  if (!reader.ReadUpToTag(kPixelData, std::set<gdcm::Tag>{kPixelData})) return std::nullopt;
  const gdcm::TransferSyntax syntax = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
  const bool explicitVr = syntax == gdcm::TransferSyntax::ExplicitVRLittleEndian;
  if (!explicitVr && syntax != gdcm::TransferSyntax::ImplicitVRLittleEndian) return std::nullopt;
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  DicomFrameLayout layout;
  const std::string photometric = text(ds, gdcm::Tag(0x0028, 0x0004));
  if (photometric != "MONOCHROME1" && photometric != "MONOCHROME2") return std::nullopt;
  if (unsignedShort(ds, gdcm::Tag(0x0028, 0x0002)).value_or(1) != 1) return std::nullopt;
  const auto rows = unsignedShort(ds, gdcm::Tag(0x0028, 0x0010));
  const auto columns = unsignedShort(ds, gdcm::Tag(0x0028, 0x0011));
  const auto allocated = unsignedShort(ds, gdcm::Tag(0x0028, 0x0100));
  const auto bitsStored = unsignedShort(ds, gdcm::Tag(0x0028, 0x0101));
  const auto highBit = unsignedShort(ds, gdcm::Tag(0x0028, 0x0102));
  const int representation = unsignedShort(ds, gdcm::Tag(0x0028, 0x0103)).value_or(0);
  if (!rows || !columns || !allocated || *rows < 1 || *columns < 1) return std::nullopt;
  if (*allocated != 8 && *allocated != 16 && *allocated != 32) return std::nullopt;
  layout.bitsStored = bitsStored.value_or(*allocated);
  // Shifted data (High Bit below Bits Stored - 1) is rare enough to leave to GDCM.
  if (layout.bitsStored < 1 || layout.bitsStored > *allocated ||
      highBit.value_or(layout.bitsStored - 1) != layout.bitsStored - 1)
    return std::nullopt;
  const bool isSigned = representation == 1;
  layout.stored = *allocated == 8    ? (isSigned ? SampleType::kInt8 : SampleType::kUint8)
                  : *allocated == 16 ? (isSigned ? SampleType::kInt16 : SampleType::kUint16)
                                     : (isSigned ? SampleType::kInt32 : SampleType::kUint32);
  layout.rows = *rows;
  layout.columns = *columns;
  const double frames = number(ds, gdcm::Tag(0x0028, 0x0008)).value_or(1.0);
  if (frames < 1.0 || frames != std::floor(frames) || frames > 2147483647.0)
    fail("DICOM file ", quoted(file), ": Number of Frames is ", frames);
  layout.frames = int(frames);
  layout.sopClass = text(ds, gdcm::Tag(0x0008, 0x0016));
  layout.modality = text(ds, gdcm::Tag(0x0008, 0x0060));
  perFrameRescale(ds, layout);

  layout.pixelOffset = reader.GetStreamCurrentPosition();
  const std::uint64_t length = declaredLength(file, layout.pixelOffset, explicitVr);
  const std::uint64_t needed = std::uint64_t(layout.columns) * std::uint64_t(layout.rows) *
                               std::uint64_t(layout.frames) * sampleSize(layout.stored);
  // Encapsulated, or shorter than the frames (the element of an icon, say): GDCM's reading
  // and voltra's pixel-data check decide, as for any file this reader does not take.
  if (length == 0xffffffffu || length < needed) return std::nullopt;
  const std::uint64_t size = fileSize(file);
  if (layout.pixelOffset + needed > size) {
    fail("DICOM file ", quoted(file), " is truncated: its pixel data declares ", length, " bytes, but only ",
         size - std::min(size, layout.pixelOffset), " follow");
  }
  return layout;
}

void readDicomFrames(const std::filesystem::path& file, const DicomFrameLayout& layout, Volume& volume) {
  const std::size_t frameVoxels = std::size_t(layout.columns) * std::size_t(layout.rows);
  if (volume.voxelCount() != frameVoxels * std::size_t(layout.frames) || volume.type() != layout.storage())
    fail("internal: the volume does not fit the DICOM frames of ", quoted(file));
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(layout.pixelOffset));
  std::vector<std::byte> frame(frameVoxels * sampleSize(layout.stored));
  for (int f = 0; f < layout.frames; ++f) {
    in.read(reinterpret_cast<char*>(frame.data()), std::streamsize(frame.size()));
    if (std::size_t(in.gcount()) != frame.size())
      fail("DICOM file ", quoted(file), ": the pixel data ends inside frame ", f, " of ", layout.frames);
    keepStoredBits(frame.data(), frameVoxels, layout.stored, layout.bitsStored);
    const glm::dvec2 r = layout.rescale[std::size_t(f)];
    convertSamples(frame, SampleLayout{.type = layout.stored, .slope = r.x, .intercept = r.y}, volume,
                   std::size_t(f) * frameVoxels);
  }
}

}  // namespace voltra::io
