#include "scene/data_defaults.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "scene/label_transfer.hpp"
#include "scene/presets.hpp"
#include "volume/column_extrema.hpp"
#include "volume/value_histogram.hpp"

namespace voltra {
namespace {

// The composite window of measured data: robust percentiles that ignore a few outliers.
constexpr double kLowPercentile = 0.005, kHighPercentile = 0.995;
// The fraction of a MIP's pixels (columns along the view) that may saturate: the top of its
// window is this percentile of the column maxima (MinIP: the mirror).
constexpr double kMipPercentile = 0.995;
// The default presets of CT and MR composite scenes, and of MIP and MinIP scenes.
constexpr const char* kCtPreset = "ct-bone";
constexpr const char* kMrPreset = "mr-default";
constexpr const char* kMipPreset = "mip-grey";
// Data has surfaces where the windowed value steps by more than kSurfaceStep between
// neighbouring voxels, at kSurfacePairs or more of the pairs along x that show anything
// (either value above the window's bottom). Measured on ../shared/data under each file's
// default window: the scans and CTs 1.5% (shear.nii.gz, under ct-bone's window) to 10.6%
// (FLAIR), ironProt 1.7%; the simulations 0.10% (nucleon) and 0.20% (hydrogen): smooth
// fields, whose shading would draw the contours of their sampling.
constexpr double kSurfaceStep = 0.2;
constexpr double kSurfacePairs = 0.005;
// An isosurface shows one colour, the table's at iso: a light grey under the shading.
constexpr double kIsosurfaceGrey = 0.9;

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return text;
}

bool isHounsfieldCt(const Scene& scene, ValueRange range) {
  const std::string modality = upper(scene.volume.modality);
  // A scan in patient coordinates that names no modality (NIfTI, MGH, NRRD) and starts at
  // air, -1000 HU or the -1024 to -3024 that scanners put outside the field of view, is a
  // CT stored in HU without a rescale: MR magnitudes are never negative.
  const bool startsAtAir = modality.empty() && scene.volume.patientFrame.value_or(false) && range.min >= -3100.0 &&
                           range.min <= -900.0 && range.max > 0.0;
  return (modality == "CT" || startsAtAir) && range.min <= kCtWindow.x && range.max >= kCtWindow.x;
}

// NIfTI, MGH and NRRD do not name the modality; a scan in patient coordinates that is not
// CT is taken as MR, what such files hold most.
bool isMr(const Scene& scene) {
  const std::string modality = upper(scene.volume.modality);
  return modality == "MR" || modality == "MRI" || (modality.empty() && scene.volume.patientFrame.value_or(false));
}

// The index axis closest to the world direction `view`: what an axis-aligned MIP shows.
int viewAxis(const Volume& volume, glm::dvec3 view) {
  const glm::dmat3 a = volume.indexToWorld();
  int best = 2;
  double bestCosine = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double cosine = std::abs(glm::dot(glm::normalize(view), glm::normalize(a[axis])));
    if (cosine > bestCosine + 1e-12) {
      best = axis;
      bestCosine = cosine;
    }
  }
  return best;
}

glm::dvec2 percentileWindow(const ValueHistogram& histogram, ValueRange range) {
  const glm::dvec2 window(histogram.percentile(kLowPercentile), histogram.percentile(kHighPercentile));
  return window.y > window.x ? window : glm::dvec2(range.min, range.max);
}

// A MIP's window keeps the composite window's low end (what is background) and takes its
// top from the column maxima along the view, so that at most 1 - kMipPercentile of the
// pixels that show anything saturate, however long the data's bright tail; MinIP mirrors it.
glm::dvec2 extremeWindow(const Volume& volume, BlendMode mode, glm::dvec2 composite, glm::dvec3 view) {
  const ValueRange range = volume.range();
  const int axis = viewAxis(volume, view);
  if (mode == BlendMode::kMip) {
    const std::optional<double> top =
        volume.isSparse() ? std::optional<double>(range.max)
                          : columnExtremePercentile(volume, axis, ColumnExtreme::kMaximum, composite.x, kMipPercentile);
    return {composite.x, top && *top > composite.x ? *top : range.max};
  }
  const std::optional<double> bottom =
      volume.isSparse() ? std::optional<double>(range.min)
                        : columnExtremePercentile(volume, axis, ColumnExtreme::kMinimum, composite.y, kMipPercentile);
  return {bottom && *bottom < composite.y ? *bottom : range.min, composite.y};
}

// The histogram, counted the first time a default needs it (a pass over the voxels).
class LazyHistogram {
 public:
  explicit LazyHistogram(const Volume& volume) : volume_(volume) {}
  const ValueHistogram& operator*() {
    if (!histogram_) histogram_.emplace(volume_);
    return *histogram_;
  }

 private:
  const Volume& volume_;
  std::optional<ValueHistogram> histogram_;
};

DataKind classify(const Scene& scene, const Volume& volume, std::vector<double>& labels) {
  const ValueRange range = volume.range();
  if (!(range.max > range.min)) return DataKind::kConstant;
  const bool generated = scene.volume.isGenerated();
  if (scene.labels.value_or(!generated)) {
    const std::optional<LabelStatistics> statistics = labelStatistics(volume);
    const bool usable = statistics && !statistics->values.empty();
    if (scene.labels == true && !usable) {
      fail("labels: true, but the volume is not a label map: it needs integer values, at most ", kMaxLabelValues,
           " distinct ones", volume.isSparse() ? " (and a dense volume)" : "");
    }
    if (usable && (scene.labels == true || isLabelMap(*statistics))) {
      labels = statistics->values;
      return DataKind::kLabels;
    }
  }
  if (generated) return DataKind::kGenerated;
  if (isHounsfieldCt(scene, range)) return DataKind::kCt;
  if (isMr(scene)) return DataKind::kMr;
  return DataKind::kOther;
}

const TransferPreset& preset(const char* name) {
  const TransferPreset* found = findTransferPreset(name);
  if (!found) fail("the default preset ", name, " is not embedded (assets/presets)");
  return *found;
}

// The default transfer function of the mode and the data, and its name.
std::pair<TransferFunction, std::string> defaultTransfer(const Scene& scene, const DataDefaults& data) {
  if (data.kind == DataKind::kLabels) {
    return {labelTransferFunction(data.labels),
            "categorical colours for " + std::to_string(data.labels.size()) + " values (label 0 clear)"};
  }
  if (data.kind == DataKind::kGenerated || data.kind == DataKind::kConstant) {
    return {TransferFunction::ramp(), "grey ramp"};
  }
  switch (scene.mode) {
    case BlendMode::kMip:
    case BlendMode::kMinip: return {preset(kMipPreset).function, kMipPreset};
    case BlendMode::kIsosurface: {
      const glm::dvec4 grey(kIsosurfaceGrey, kIsosurfaceGrey, kIsosurfaceGrey, 1.0);
      return {TransferFunction({{0.0, grey}, {1.0, grey}}), "light grey surface"};
    }
    case BlendMode::kComposite:
      if (data.kind == DataKind::kCt) return {preset(kCtPreset).function, kCtPreset};
      if (data.kind == DataKind::kMr) return {preset(kMrPreset).function, kMrPreset};
      break;
    case BlendMode::kAverage:
    case BlendMode::kAdditive: break;
  }
  return {TransferFunction::ramp(), "grey ramp"};
}

glm::dvec2 defaultWindow(const Scene& scene, const Volume& volume, const DataDefaults& data, glm::dvec3 view,
                         LazyHistogram& histogram) {
  const ValueRange range = volume.range();
  switch (data.kind) {
    // The value at the bottom of the window, where the usual transfer functions are clear.
    case DataKind::kConstant: return {range.min, range.min + 1.0};
    case DataKind::kLabels: return labelWindow(data.labels);
    case DataKind::kGenerated: return {range.min, range.max};
    default: break;
  }
  // A preset's window is in Hounsfield units: for CT data only (other data keeps its own).
  if (data.kind == DataKind::kCt && scene.presetWindow) return *scene.presetWindow;
  if (!scene.given.transferFunction && data.kind == DataKind::kCt && scene.mode == BlendMode::kComposite) {
    return *preset(kCtPreset).window;
  }
  const glm::dvec2 composite = data.kind == DataKind::kCt ? kCtWindow : percentileWindow(*histogram, volume.range());
  if (scene.mode == BlendMode::kMip || scene.mode == BlendMode::kMinip) {
    return extremeWindow(volume, scene.mode, composite, view);
  }
  return composite;
}

// The iso value on the object's boundary: Otsu's threshold of the voxels in the window,
// which separates background from object in data that has both (and bone from soft tissue
// in a CT's window); for a label map, halfway between its first two values.
double defaultIso(glm::dvec2 window, const DataDefaults& data, LazyHistogram& histogram) {
  switch (data.kind) {
    case DataKind::kGenerated:
    case DataKind::kConstant: return 0.5;
    case DataKind::kLabels: return (0.5 * (data.labels[0] + data.labels[1]) - window.x) / (window.y - window.x);
    default: break;
  }
  const double threshold = (*histogram).otsuThreshold(window.x, window.y);
  return std::clamp((threshold - window.x) / (window.y - window.x), 0.0, 1.0);
}

DataDescription describe(const DataDefaults& data, const Volume& volume) {
  switch (data.kind) {
    case DataKind::kGenerated: return {"generated"};
    case DataKind::kConstant: return {"constant (" + constantValueName(volume) + ")"};
    case DataKind::kLabels: {
      const std::size_t labels =
          std::size_t(std::count_if(data.labels.begin(), data.labels.end(), [](double v) { return v != 0.0; }));
      return {"label map, " + std::to_string(labels) + (labels == 1 ? " label" : " labels"), labels};
    }
    case DataKind::kCt: return {"CT in Hounsfield units"};
    case DataKind::kMr: return {"MR"};
    case DataKind::kOther: break;
  }
  return {"measurements (no modality)"};
}

}  // namespace

bool hasSurfaces(const Volume& volume, glm::dvec2 window) {
  if (volume.isSparse()) return false;
  const double scale = 1.0 / (window.y - window.x);
  const int rowLength = volume.dims().x;
  std::uint64_t shown = 0, steps = 0;
  volume.visit([&](auto voxels) {
    for (std::size_t row = 0; row + std::size_t(rowLength) <= voxels.size(); row += std::size_t(rowLength)) {
      double previous = std::clamp((double(voxels[row]) - window.x) * scale, 0.0, 1.0);
      for (int x = 1; x < rowLength; ++x) {
        const double w = std::clamp((double(voxels[row + std::size_t(x)]) - window.x) * scale, 0.0, 1.0);
        if (w > 0.0 || previous > 0.0) {
          ++shown;
          steps += std::abs(w - previous) > kSurfaceStep ? 1 : 0;
        }
        previous = w;
      }
    }
  });
  return shown > 0 && double(steps) >= kSurfacePairs * double(shown);
}

std::string constantValueName(const Volume& volume) {
  const Volume::NonFiniteCounts& replaced = volume.nonFiniteReplaced();
  if (replaced.total() == volume.voxelCount()) {
    if (replaced.nan == replaced.total()) return "NaN";
    if (replaced.positiveInfinity == replaced.total()) return "inf";
    if (replaced.negativeInfinity == replaced.total()) return "-inf";
    return "NaN and infinities";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", volume.range().min);
  return text;
}

DataDefaults applyDataDefaults(Scene& scene, const Volume& volume, glm::dvec3 view) {
  DataDefaults data;
  data.kind = classify(scene, volume, data.labels);
  data.description = describe(data, volume);
  if (!scene.given.transferFunction) {
    auto [function, name] = defaultTransfer(scene, data);
    scene.transferFunction = std::move(function);
    data.transferName = std::move(name);
  }
  const bool windowGiven = scene.window.has_value();
  LazyHistogram histogram(volume);
  if (!windowGiven) scene.window = defaultWindow(scene, volume, data, view, histogram);
  if (data.kind == DataKind::kLabels) {
    if (!scene.given.interpolation) scene.interpolation = Interpolation::kNearest;
    if (!scene.given.lutSize) scene.lutSize = labelTableSize(data.labels, scene.lutSize, 16384);
  }
  if (!scene.given.shading) {
    const bool surfaces =
        scene.mode == BlendMode::kComposite &&
        (data.kind == DataKind::kLabels ||
         ((data.kind == DataKind::kCt || data.kind == DataKind::kMr || data.kind == DataKind::kOther) &&
          hasSurfaces(volume, *scene.window)));
    if (scene.mode == BlendMode::kIsosurface || surfaces) scene.shading.enabled = true;
  }
  if (!scene.given.iso) scene.iso = defaultIso(*scene.window, data, histogram);
  if (data.kind == DataKind::kConstant && !windowGiven && scene.transferFunction.evaluate(0.0).a == 0.0) {
    data.warnings.push_back("volume is constant (" + constantValueName(volume) + "): nothing to show");
  }
  return data;
}

}  // namespace voltra
