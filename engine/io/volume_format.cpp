#include "io/volume_format.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "core/error.hpp"
#include "io/dicom_series.hpp"
#include "io/image_stack_reader.hpp"
#include "io/raw_sidecar.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

std::string lowerName(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return name;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string head(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string out(bytes, '\0');
  in.read(out.data(), std::streamsize(bytes));
  out.resize(std::size_t(in.gcount()));
  return out;
}

const char* kAccepted =
    "NRRD (.nrrd, .nhdr), NIfTI (.nii, .nii.gz, .hdr), MetaImage (.mhd, .mha), DICOM (.dcm or a folder), TIFF (.tif), "
    "VTK (.vtk, .vti, .pvti, .slc), vtk.js (a folder with index.json), FreeSurfer (.mgh, .mgz), MINC (.mnc), "
    "Voreen (.vvd), OpenVDB (.vdb), image stacks (a folder of numbered images) and raw (with volume.dims and "
    "volume.type, or a sidecar <file>.json)";

}  // namespace

std::string volumeFormatName(VolumeFormat format) {
  switch (format) {
    case VolumeFormat::kRaw: return "raw";
    case VolumeFormat::kRawSidecar: return "raw (sidecar)";
    case VolumeFormat::kNrrd: return "NRRD";
    case VolumeFormat::kNifti: return "NIfTI";
    case VolumeFormat::kMetaImage: return "MetaImage";
    case VolumeFormat::kDicomFile: return "DICOM";
    case VolumeFormat::kDicomSeries: return "DICOM series";
    case VolumeFormat::kTiff: return "TIFF";
    case VolumeFormat::kImageStack: return "image stack";
    case VolumeFormat::kVtkLegacy: return "VTK legacy";
    case VolumeFormat::kVti: return "VTK XML image data";
    case VolumeFormat::kPvti: return "VTK XML parallel image data";
    case VolumeFormat::kSlc: return "VTK SLC";
    case VolumeFormat::kMinc: return "MINC";
    case VolumeFormat::kVtkJs: return "vtk.js image";
    case VolumeFormat::kMgh: return "FreeSurfer MGH";
    case VolumeFormat::kVoreen: return "Voreen";
    case VolumeFormat::kVdb: return "OpenVDB";
  }
  return "?";
}

VolumeFormat detectVolumeFormat(const std::filesystem::path& path, bool raw) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail("volume file ", quoted(path), " does not exist");
  const std::string name = lowerName(path);
  if (std::filesystem::is_directory(status)) {
    if (raw) fail("volume file ", quoted(path), " is a directory, not a raw file");
    for (const char* single : {".nrrd", ".nhdr", ".nii", ".nii.gz", ".mhd", ".mha", ".vtk", ".mgh", ".mgz", ".vvd",
                               ".vdb", ".dcm", ".tif", ".tiff", ".raw", ".slc", ".mnc", ".mnc2", ".pvti"}) {
      if (endsWith(name, single)) fail("volume file ", quoted(path), " is a directory, not a file");
    }
    if (std::filesystem::is_regular_file(path / "index.json", ec)) return VolumeFormat::kVtkJs;
    if (std::filesystem::is_empty(path, ec)) {
      fail("volume folder ", quoted(path),
           " is empty (a folder should hold a DICOM series, numbered images or a vtk.js index.json)");
    }
    if (looksLikeDicomDirectory(path)) return VolumeFormat::kDicomSeries;
    if (looksLikeImageStack(path)) return VolumeFormat::kImageStack;
    fail("volume folder ", quoted(path),
         " holds no DICOM files, numbered images (.tif, .png, ...) or vtk.js index.json");
  }
  if (!std::filesystem::is_regular_file(status)) fail("volume file ", quoted(path), " is not a regular file");
  if (raw) return VolumeFormat::kRaw;
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return VolumeFormat::kNrrd;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz") || endsWith(name, ".hdr") || endsWith(name, ".hdr.gz"))
    return VolumeFormat::kNifti;
  if (endsWith(name, ".mhd") || endsWith(name, ".mha")) return VolumeFormat::kMetaImage;
  if (endsWith(name, ".vtk")) return VolumeFormat::kVtkLegacy;
  if (endsWith(name, ".vti")) return VolumeFormat::kVti;
  if (endsWith(name, ".pvti")) return VolumeFormat::kPvti;
  if (endsWith(name, ".slc")) return VolumeFormat::kSlc;
  if (endsWith(name, ".mnc") || endsWith(name, ".mnc2")) return VolumeFormat::kMinc;
  if (name == "index.json") return VolumeFormat::kVtkJs;
  if (endsWith(name, ".mgh") || endsWith(name, ".mgz")) return VolumeFormat::kMgh;
  if (endsWith(name, ".vvd")) return VolumeFormat::kVoreen;
  if (endsWith(name, ".vdb")) return VolumeFormat::kVdb;
  if (endsWith(name, ".tif") || endsWith(name, ".tiff")) return VolumeFormat::kTiff;
  if (endsWith(name, ".dcm") || endsWith(name, ".ima") || endsWith(name, ".dicom")) return VolumeFormat::kDicomFile;
  if (findRawSidecar(path)) return VolumeFormat::kRawSidecar;
  // No telling name: the first bytes.
  const std::string bytes = head(path, 352);
  if (bytes.rfind("NRRD", 0) == 0) return VolumeFormat::kNrrd;
  if (bytes.size() >= 132 && bytes.compare(128, 4, "DICM") == 0) return VolumeFormat::kDicomFile;
  if (bytes.size() >= 348 && (bytes.compare(344, 3, "n+1") == 0 || bytes.compare(344, 3, "ni1") == 0))
    return VolumeFormat::kNifti;
  if (bytes.rfind("# vtk DataFile", 0) == 0) return VolumeFormat::kVtkLegacy;
  if (bytes.rfind("ObjectType", 0) == 0 || bytes.rfind("NDims", 0) == 0) return VolumeFormat::kMetaImage;
  const std::size_t word = bytes.find_first_not_of(" \t\r\n");  // SLC: the magic number 11111
  if (word != std::string::npos && bytes.compare(word, 5, "11111") == 0 && word + 5 < bytes.size() &&
      std::isspace(static_cast<unsigned char>(bytes[word + 5]))) {
    return VolumeFormat::kSlc;
  }
  if (endsWith(name, ".raw") || endsWith(name, ".bin") || endsWith(name, ".dat")) {
    fail("volume file ", quoted(path),
         " is headerless raw: give volume.dims and volume.type in the scene, or a sidecar ",
         quoted(path.string() + ".json"), " (docs/io.md)");
  }
  fail("volume file ", quoted(path), ": unknown format (voltra reads ", kAccepted, ")");
}

}  // namespace voltra::io
