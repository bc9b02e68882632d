#include "view/camera_controller.hpp"

#include <cmath>

#include "core/error.hpp"

namespace voltra::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Rodrigues' rotation of v about the unit axis k by `radians`.
glm::dvec3 rotate(glm::dvec3 v, glm::dvec3 k, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
}

struct Frame {
  glm::dvec3 eye, target, forward, right, up;
  double distance;
};

Frame frameOf(const CameraSettings& camera) {
  if (!camera.eye || !camera.target || !camera.up) fail("camera: eye, target and up must be resolved");
  Frame f;
  f.eye = *camera.eye;
  f.target = *camera.target;
  f.distance = glm::length(f.target - f.eye);
  if (!(f.distance > 0.0)) fail("camera: the eye is at the target");
  f.forward = (f.target - f.eye) / f.distance;
  f.right = glm::normalize(glm::cross(f.forward, *camera.up));
  f.up = glm::cross(f.right, f.forward);
  return f;
}

}  // namespace

CameraSettings orbit(const CameraSettings& camera, double azimuthDeg, double elevationDeg) {
  const Frame f = frameOf(camera);
  glm::dvec3 offset = f.eye - f.target;
  glm::dvec3 up = f.up;
  const double azimuth = azimuthDeg * kPi / 180.0, elevation = elevationDeg * kPi / 180.0;
  offset = rotate(offset, f.up, azimuth);
  const glm::dvec3 right = rotate(f.right, f.up, azimuth);
  offset = rotate(offset, right, -elevation);
  up = rotate(up, right, -elevation);
  CameraSettings out = camera;
  out.eye = f.target + offset;
  out.up = up;
  return out;
}

CameraSettings pan(const CameraSettings& camera, glm::dvec2 shift) {
  const Frame f = frameOf(camera);
  const double height = camera.projection == Projection::kOrthographic && camera.orthoHeight
                            ? *camera.orthoHeight
                            : 2.0 * f.distance * std::tan(camera.fovDeg * kPi / 360.0);
  const glm::dvec3 move = (f.right * shift.x + f.up * shift.y) * height;
  CameraSettings out = camera;
  out.eye = f.eye + move;
  out.target = f.target + move;
  return out;
}

CameraSettings zoom(const CameraSettings& camera, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) fail("zoom factor ", factor, ": must be positive and finite");
  const Frame f = frameOf(camera);
  CameraSettings out = camera;
  if (camera.projection == Projection::kOrthographic && camera.orthoHeight) {
    out.orthoHeight = *camera.orthoHeight / factor;
  } else {
    out.eye = f.target - f.forward * (f.distance / factor);
  }
  return out;
}

CameraSettings axisView(const CameraSettings& camera, AxisView view, glm::dvec3 preferredUp) {
  const Frame f = frameOf(camera);
  static constexpr glm::dvec3 kAxes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::dvec3 axis = kAxes[static_cast<int>(view)];
  glm::dvec3 up = glm::normalize(preferredUp);
  // Up must not lie along the view; 0.99 leaves the right axis well defined.
  if (std::abs(glm::dot(up, axis)) > 0.99) up = std::abs(axis.z) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  CameraSettings out = camera;
  out.eye = f.target + axis * f.distance;
  out.up = glm::normalize(up - axis * glm::dot(up, axis));
  return out;
}

std::optional<AxisView> parseAxisView(std::string_view name) {
  static constexpr std::string_view kNames[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int i = 0; i < 6; ++i) {
    if (name == kNames[i]) return static_cast<AxisView>(i);
  }
  return std::nullopt;
}

namespace {

struct PatientSide {
  std::string_view name;
  glm::dvec3 towardsEye;  // from the target, in LPS
  glm::dvec3 up;
};

// LPS: anterior is -y, posterior +y, left +x, right -x, superior +z, inferior -z.
constexpr PatientSide kPatientSides[] = {{"anterior", {0, -1, 0}, {0, 0, 1}}, {"posterior", {0, 1, 0}, {0, 0, 1}},
                                         {"left", {1, 0, 0}, {0, 0, 1}},      {"right", {-1, 0, 0}, {0, 0, 1}},
                                         {"superior", {0, 0, 1}, {0, -1, 0}}, {"inferior", {0, 0, -1}, {0, -1, 0}}};

}  // namespace

CameraSettings patientView(const CameraSettings& camera, PatientView view) {
  const Frame f = frameOf(camera);
  const PatientSide& side = kPatientSides[static_cast<int>(view)];
  CameraSettings out = camera;
  out.eye = f.target + side.towardsEye * f.distance;
  out.up = side.up;
  return out;
}

std::optional<PatientView> parsePatientView(std::string_view name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kPatientSides[i].name) return static_cast<PatientView>(i);
  }
  return std::nullopt;
}

std::string_view patientViewName(PatientView view) { return kPatientSides[static_cast<int>(view)].name; }

}  // namespace voltra::view
