#include "scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/stopwatch.hpp"
#include "scene/data_defaults.hpp"
#include "scene/framing.hpp"
#include "scene/placement.hpp"
#include "volume/contributing_bounds.hpp"
#include "volume/volume.hpp"

namespace voltra {
namespace {

// The default camera leaves 5% of the image around what it frames.
constexpr double kMargin = 1.05;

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

std::optional<Representation> Scene::histogramImage() const {
  switch (renderMode) {
    case RenderMode::kHistogram2d: return Representation::kHistogram2d;
    case RenderMode::kHistogramIntensity: return Representation::kHistogramIntensity;
    case RenderMode::kHistogramGradient: return Representation::kHistogramGradient;
    default: return std::nullopt;
  }
}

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

SkipRule skipRuleFor(BlendMode mode) {
  switch (mode) {
    case BlendMode::kComposite: return SkipRule::kTransparent;
    case BlendMode::kMip: return SkipRule::kTransparentBelowMax;
    case BlendMode::kMinip: return SkipRule::kTransparentAboveMin;
    case BlendMode::kAverage: return SkipRule::kNever;
    case BlendMode::kAdditive: return SkipRule::kZero;
    case BlendMode::kIsosurface: return SkipRule::kIsoRange;
  }
  return SkipRule::kNever;
}

DataDescription resolveDefaults(Scene& scene, const Volume& volume) {
  const glm::dmat3 a = volume.indexToWorld();
  const glm::dvec3 centre = volume.origin + a * (glm::dvec3(volume.dims()) * 0.5);
  const double radius = 0.5 * glm::length(a * glm::dvec3(volume.dims()));
  auto& camera = scene.camera;
  const bool patient = scene.volume.patientFrame.value_or(false);
  // Looking down -z with +y up; a patient from the front (anterior is -y in LPS), head up,
  // so that the patient's left is on the image's right (or see patientView).
  const glm::dvec3 extent = glm::abs(a[0]) * double(volume.dims().x) + glm::abs(a[1]) * double(volume.dims().y) +
                            glm::abs(a[2]) * double(volume.dims().z);
  const PatientView patientDefault = patientView(extent);
  const glm::dvec3 towardsEye = patient ? patientDefault.towardsEye : glm::dvec3(0.0, 0.0, 1.0);
  // Where the camera looks, known before its target is: MIP windows are read along it.
  const glm::dvec3 look = camera.eye ? camera.target.value_or(centre) - *camera.eye : -towardsEye;
  if (glm::length(look) == 0.0) fail("camera: eye and target coincide");

  Stopwatch clock;
  const DataDefaults data = applyDataDefaults(scene, volume, look);
  for (const std::string& warning : data.warnings) log::warning(warning);
  const double dataMs = clock.elapsedMs();

  // The camera frames where samples contribute under the scene's classification (a
  // generated test signal: its whole box), so that an object in a large box fills the frame.
  IndexBounds framed{glm::dvec3(0.0), glm::dvec3(volume.dims())};
  std::vector<glm::dvec3> points;
  // A perspective camera whose eye and target are given has nothing to frame (its ortho
  // height, unused, is fitted to the box): the skip plan is not worth its 70 to 280 ms.
  const bool frames =
      !camera.target || !camera.eye || (camera.projection == Projection::kOrthographic && !camera.orthoHeight);
  if (!scene.volume.isGenerated() && frames) {
    const TransferLut lut = bakeTransferLut(scene.transferFunction, scene.lutSize, lutStepRatio(scene));
    const SkipCriteria criteria{.rule = skipRuleFor(scene.mode),
                                .lut = &lut,
                                .window = makeWindowMap(volume, scene.window->x, scene.window->y),
                                .iso = scene.iso};
    if (const std::optional<ContributingRegion> region = contributingRegion(volume, criteria)) {
      framed = region->bounds;
      for (const IndexBounds& cell : region->cells) {
        const BoxCorners corners = worldCorners(cell.lo, cell.hi, volume.origin, a);
        points.insert(points.end(), corners.begin(), corners.end());
      }
    }
  }
  if (points.empty()) {
    const BoxCorners corners = worldCorners(framed.lo, framed.hi, volume.origin, a);
    points.assign(corners.begin(), corners.end());
  }
  glm::dvec3 framedCentre = volume.origin + a * (0.5 * (framed.lo + framed.hi));
  if (scene.animation) {
    // A transition travels to histograms beside the volume (lifted along its normal on the
    // way): the view holds both.
    const AnimationSettings& animation = *scene.animation;
    const double lift = animation.degree >= 2 ? animation.lift : 0.0;
    for (const Representation histogram : animation.histograms()) {
      const BoxCorners square = placedSquareCorners(placementOf(volume, animation, histogram), lift);
      points.insert(points.end(), square.begin(), square.end());
    }
    glm::dvec3 lo = points.front(), hi = points.front();
    for (const glm::dvec3& point : points) {
      lo = glm::min(lo, point);
      hi = glm::max(hi, point);
    }
    framedCentre = 0.5 * (lo + hi);
  }
  if (!camera.target) camera.target = framedCentre;
  const glm::dvec3 view = camera.eye ? *camera.target - *camera.eye : -towardsEye;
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
  const double aspect = double(scene.image.width) / double(scene.image.height);
  const ViewAxes axes{glm::normalize(view), *camera.up};
  if (!camera.eye) {
    // Perspective: the nearest eye that holds the box's corners with 5% to spare;
    // orthographic rays start at the volume whatever the distance.
    const double distance = camera.projection == Projection::kPerspective
                                ? fitPerspectiveDistance(points, *camera.target, axes, camera.fovDeg, aspect, kMargin)
                                : 2.0 * radius;
    camera.eye = *camera.target + distance * towardsEye;
  }
  if (!camera.orthoHeight) camera.orthoHeight = fitOrthoHeight(points, *camera.target, axes, aspect, kMargin);
  log::info("defaults from the data (", data.description.text,
            data.transferName.empty() ? "" : concat("; transfer function: ", data.transferName), ") in ", dataMs,
            " ms, framing in ", clock.elapsedMs() - dataMs, " ms");
  return data.description;
}

}  // namespace voltra
