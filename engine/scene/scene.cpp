#include "scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "volume/volume.hpp"

namespace voltra {
namespace {

// The default window of a CT in Hounsfield units: from fat (-100) to dense bone (+1500),
// so that air is transparent, soft tissue faint under the ramp and bone bright (docs/io.md).
constexpr glm::dvec2 kCtWindow{-100.0, 1500.0};
// The default window of other data: robust percentiles that ignore a few outliers.
constexpr double kLowPercentile = 0.005, kHighPercentile = 0.995;

bool isCt(const std::string& modality) {
  std::string upper = modality;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  return upper == "CT";
}

// The kLowPercentile and kHighPercentile values of the finite voxels, from a histogram:
// exact bins for integer types (one per value), 4096 bins over the range for float32.
// A sparse volume counts the voxels that differ from its background: its inactive space
// (most of a sparse grid's box) would otherwise put both percentiles on the background.
glm::dvec2 percentileWindow(const Volume& volume, ValueRange range) {
  const bool exact = isInteger(volume.type()) && range.max - range.min < 65536.0;
  const std::size_t bins = exact ? std::size_t(range.max - range.min) + 1 : 4096;
  const double scale = exact ? 1.0 : double(bins) / (range.max - range.min);
  std::vector<std::uint64_t> histogram(bins, 0);
  std::uint64_t total = 0;
  const std::optional<float> background = volume.sparseBackground();
  volume.forEachValue([&](double x, std::uint64_t count) {
    if (!std::isfinite(x) || (background && x == double(*background))) return;
    histogram[std::min(bins - 1, std::size_t((x - range.min) * scale))] += count;
    total += count;
  });
  auto valueAt = [&](double fraction) {
    const double target = fraction * double(total);
    double seen = 0.0;
    for (std::size_t b = 0; b < bins; ++b) {
      if (seen + double(histogram[b]) >= target && histogram[b] > 0) {
        // Inside bin b, linearly (exact bins hold one value: the value itself).
        const double t = exact ? 0.0 : (target - seen) / double(histogram[b]);
        return range.min + (double(b) + t) / scale;
      }
      seen += double(histogram[b]);
    }
    return range.max;
  };
  return {valueAt(kLowPercentile), valueAt(kHighPercentile)};
}

glm::dvec2 defaultWindow(const Scene& scene, const Volume& volume) {
  const ValueRange range = volume.range();
  // A constant volume has no range to span: its value maps to the top of the window.
  if (!(range.max > range.min)) return glm::dvec2(range.min - 1.0, range.max);
  // Generated volumes are exact test signals: their whole range.
  if (scene.volume.isGenerated()) return glm::dvec2(range.min, range.max);
  if (isCt(scene.volume.modality) && range.min <= kCtWindow.x && range.max >= kCtWindow.x) return kCtWindow;
  const glm::dvec2 window = percentileWindow(volume, range);
  return window.y > window.x ? window : glm::dvec2(range.min, range.max);
}

// Default views of a volume in the patient frame (LPS): from the front, head up, unless the
// volume is a slab too thin for that (an axial slab seen from the front is a line): then
// along its thin axis, as radiologists show it: an axial slab from the feet with anterior
// up, a sagittal slab from the patient's left, head up. `extent`: the world bounding box.
struct PatientView {
  glm::dvec3 towardsEye;
  glm::dvec3 up;
};

PatientView patientView(glm::dvec3 extent) {
  const PatientView front{{0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}};
  const PatientView axial{{0.0, 0.0, -1.0}, {0.0, -1.0, 0.0}};
  const PatientView lateral{{1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  const double frontArea = extent.x * extent.z, axialArea = extent.x * extent.y, lateralArea = extent.y * extent.z;
  // The front view unless another shows more than twice the area.
  if (2.0 * frontArea >= std::max(axialArea, lateralArea)) return front;
  return axialArea >= lateralArea ? axial : lateral;
}

}  // namespace

std::optional<TransferRamps> exactTransfer(const Scene& scene) {
  if (scene.transferEvaluation == TransferEvaluation::kTable) return std::nullopt;
  std::string whyNot;
  std::optional<TransferRamps> ramps;
  if (scene.mode != BlendMode::kComposite) {
    whyNot = concat("mode ", nameOf(scene.mode), " reads the table (once per ray)");
  } else if (scene.classification != Classification::kPost) {
    whyNot = concat("classification ", nameOf(scene.classification), " reads its own tables");
  } else {
    ramps = exactTransferRamps(scene.transferFunction, lutStepRatio(scene), &whyNot);
  }
  if (!ramps && scene.transferEvaluation == TransferEvaluation::kExact) {
    fail("transfer_evaluation \"exact\" is not possible here: ", whyNot);
  }
  return ramps;
}

void resolveDefaults(Scene& scene, const Volume& volume) {
  if (!scene.window) scene.window = defaultWindow(scene, volume);
  const glm::dmat3 a = volume.indexToWorld();
  const glm::dvec3 centre = volume.origin + a * (glm::dvec3(volume.dims()) * 0.5);
  const double radius = 0.5 * glm::length(a * glm::dvec3(volume.dims()));
  auto& camera = scene.camera;
  const bool patient = scene.volume.patientFrame.value_or(false);
  if (!camera.target) camera.target = centre;
  const double halfFov = camera.fovDeg * std::numbers::pi / 360.0;
  // Looking down -z with +y up; a patient from the front (anterior is -y in LPS), head up,
  // so that the patient's left is on the image's right (or see patientView).
  const glm::dvec3 extent = glm::abs(a[0]) * double(volume.dims().x) + glm::abs(a[1]) * double(volume.dims().y) +
                            glm::abs(a[2]) * double(volume.dims().z);
  const PatientView patientDefault = patientView(extent);
  if (!camera.eye) {
    // Frame the bounding sphere.
    const double distance =
        camera.projection == Projection::kPerspective ? 1.05 * radius / std::sin(halfFov) : 2.0 * radius;
    camera.eye = *camera.target + distance * (patient ? patientDefault.towardsEye : glm::dvec3(0.0, 0.0, 1.0));
  }
  if (!camera.orthoHeight) camera.orthoHeight = 2.1 * radius;
  const glm::dvec3 view = *camera.target - *camera.eye;
  if (glm::length(view) == 0.0) fail("camera: eye and target coincide");
  auto parallelToView = [&](glm::dvec3 up) {
    return glm::length(glm::cross(view, up)) <= 1e-12 * glm::length(view) * glm::length(up);
  };
  if (!camera.up) {
    // A given eye keeps the default view's up where it can: superior for a patient
    // (anterior when looking along the body axis), else +y (-z when looking along y).
    const glm::dvec3 preferred = patient ? patientDefault.up : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 fallback =
        patient ? (patientDefault.up.z != 0.0 ? glm::dvec3(0.0, -1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0))
                : glm::dvec3(0.0, 0.0, -1.0);
    camera.up = parallelToView(preferred) ? fallback : preferred;
  }
  if (parallelToView(*camera.up)) fail("camera: up is parallel to the viewing direction");
}

}  // namespace voltra
