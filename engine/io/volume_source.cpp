#include "io/volume_source.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "io/dicom_series.hpp"
#include "io/image_stack_reader.hpp"
#include "io/itk_reader.hpp"
#include "io/memory_probe.hpp"
#include "io/mgh_reader.hpp"
#include "io/nifti_reader.hpp"
#include "io/raw_sidecar.hpp"
#include "io/slc_reader.hpp"
#include "io/vdb_reader.hpp"
#include "io/volume_format.hpp"
#include "io/volume_limits.hpp"
#include "io/vti_reader.hpp"
#include "io/vtk_legacy_reader.hpp"
#include "io/vtkjs_reader.hpp"
#include "io/vvd_reader.hpp"
#include "volume/generate.hpp"

namespace voltra::io {
namespace {

RawVolumeInfo rawInfo(const VolumeSource& source, VolumeFormat format) {
  RawVolumeInfo info;
  if (format == VolumeFormat::kRawSidecar) info = readRawSidecar(*findRawSidecar(source.file), source.file);
  info.file = source.file;
  if (source.isRaw()) {
    info.dims = {source.dims.x, source.dims.y, source.dims.z};
    info.type = *parseSampleType(source.rawType);
  }
  if (source.bigEndian) info.bigEndian = *source.bigEndian;
  if (source.headerBytes) info.headerBytes = *source.headerBytes;
  return info;
}

LoadedVolume readFile(const VolumeSource& source) {
  const VolumeFormat format = detectVolumeFormat(source.file, source.isRaw());
  const bool raw = format == VolumeFormat::kRaw || format == VolumeFormat::kRawSidecar;
  if (!raw && (source.bigEndian || source.headerBytes)) {
    fail(source.bigEndian ? "volume.endianness" : "volume.header_bytes", ": only for raw files (", quoted(source.file),
         " is ", volumeFormatName(format), ", whose header says)");
  }
  const ReadOptions options{.component = source.component};
  switch (format) {
    case VolumeFormat::kRaw:
    case VolumeFormat::kRawSidecar: {
      LoadedVolume loaded = readRawVolume(rawInfo(source, format), options);
      if (format == VolumeFormat::kRawSidecar) loaded.info.format = "raw (sidecar)";
      return loaded;
    }
    case VolumeFormat::kNrrd: return readWithItk(source.file, ItkFormat::kNrrd, options);
    case VolumeFormat::kMetaImage: return readWithItk(source.file, ItkFormat::kMetaImage, options);
    case VolumeFormat::kVtkLegacy: return readVtkLegacy(source.file, options);
    case VolumeFormat::kTiff: return readWithItk(source.file, ItkFormat::kTiff, options);
    case VolumeFormat::kDicomFile: return readWithItk(source.file, ItkFormat::kDicomFile, options);
    case VolumeFormat::kDicomSeries: return readDicomSeries(source.file, options);
    case VolumeFormat::kNifti: return readNifti(source.file, options);
    case VolumeFormat::kVti: return readVti(source.file, options);
    case VolumeFormat::kPvti: return readPvti(source.file, options);
    case VolumeFormat::kSlc: return readSlc(source.file, options);
    case VolumeFormat::kMinc: return readWithItk(source.file, ItkFormat::kMinc, options);
    case VolumeFormat::kVtkJs: return readVtkJs(source.file, options);
    case VolumeFormat::kMgh: return readMgh(source.file, options);
    case VolumeFormat::kVoreen: return readVvd(source.file, options);
    case VolumeFormat::kVdb: return readVdb(source.file, options);
    case VolumeFormat::kImageStack: return readImageStack(source.file, options);
  }
  fail("internal: unhandled format");
}

// A header can say anything: geometry that would make the renderer divide by zero or
// produce NaN is refused here, whatever the format.
void checkGeometry(const Volume& volume, const std::string& name) {
  for (int i = 0; i < 3; ++i) {
    if (!(volume.spacing[i] > 0.0) || !std::isfinite(volume.spacing[i])) {
      fail(name, ": spacing ", volume.spacing[i], " on axis ", i,
           " (it must be finite and > 0; set volume.spacing to override)");
    }
    if (!std::isfinite(volume.origin[i])) fail(name, ": the origin is not finite");
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(volume.direction[i][j])) fail(name, ": the direction matrix is not finite");
    }
  }
  if (std::abs(glm::determinant(volume.direction)) < 1e-6) {
    fail(name, ": the direction matrix is degenerate (axes parallel); set volume.direction to override");
  }
}

// HU-like: the rescaled data starts at air (-1000 HU, or the -1024 / -2048 / -3024 that
// scanners put outside the field of view) and reaches tissue.
bool looksLikeHounsfield(const LoadedVolume& loaded) {
  if (!loaded.info.rescale) return false;
  const ValueRange range = loaded.volume.range();
  return range.min >= -3100.0 && range.min <= -900.0 && range.max > 0.0;
}

}  // namespace

LoadedVolume loadVolume(const VolumeSource& source) {
  Stopwatch clock;
  PeakMemoryProbe memory;
  if (source.isGenerated()) {
    LoadedVolume loaded{generateVolume(source.generator, source.dims, source.value, source.type), 0, {}};
    loaded.volume.spacing = source.spacing.value_or(glm::dvec3(1.0));
    loaded.volume.origin = source.origin.value_or(glm::dvec3(0.0));
    if (source.direction) loaded.volume.direction = *source.direction;
    loaded.nonFiniteVoxels = loaded.volume.sanitizeNonFinite();
    loaded.info.format = "generated (" + source.generator + ")";
    loaded.info.fileType = std::string(voxelTypeName(source.type));
    loaded.info.loadMs = clock.elapsedMs();
    return loaded;
  }
  LoadedVolume loaded = readFile(source);
  const std::string name = concat("volume file ", quoted(source.file));
  if (source.spacing) loaded.volume.spacing = *source.spacing;
  if (source.origin) loaded.volume.origin = *source.origin;
  if (source.direction) loaded.volume.direction = *source.direction;
  checkGeometry(loaded.volume, name);
  loaded.nonFiniteVoxels = loaded.volume.sanitizeNonFinite();
  if (loaded.nonFiniteVoxels == loaded.volume.voxelCount()) {
    log::warning(name, ": all ", loaded.nonFiniteVoxels, " voxels are NaN or infinite");
  } else if (loaded.nonFiniteVoxels > 0) {
    log::warning(name, ": ", loaded.nonFiniteVoxels,
                 " NaN or infinite voxels treated as empty (set to the minimum finite value ",
                 loaded.volume.range().min, ")");
  }
  if (loaded.info.modality.empty() && looksLikeHounsfield(loaded)) {
    loaded.info.modality = "CT";
    loaded.info.notes.push_back("rescaled values look like Hounsfield units: treated as CT");
  }
  loaded.info.loadMs = clock.elapsedMs();
  loaded.info.peakRssDeltaBytes = memory.peakGrowthBytes();
  log::info("loaded ", quoted(source.file), " (", loaded.info.format, ", ", loaded.volume.dims().x, "x",
            loaded.volume.dims().y, "x", loaded.volume.dims().z, " ", voxelTypeName(loaded.volume.type()), ") in ",
            loaded.info.loadMs, " ms");
  return loaded;
}

void adoptFileDefaults(VolumeSource& source, const LoadedVolume& loaded) {
  if (source.modality.empty()) source.modality = loaded.info.modality;
  if (!source.patientFrame) source.patientFrame = loaded.info.patientFrame;
}

}  // namespace voltra::io
