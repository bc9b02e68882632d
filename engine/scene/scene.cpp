#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "volume/volume.hpp"

namespace voltra {

void resolveDefaults(Scene& scene, const Volume& volume) {
  if (!scene.window) {
    const ValueRange range = volume.range();
    // A constant volume has no range to span: its value maps to the top of the window.
    scene.window = range.max > range.min ? glm::dvec2(range.min, range.max) : glm::dvec2(range.min - 1.0, range.max);
  }
  const glm::dmat3 a = volume.indexToWorld();
  const glm::dvec3 centre = volume.origin + a * (glm::dvec3(volume.dims()) * 0.5);
  const double radius = 0.5 * glm::length(a * glm::dvec3(volume.dims()));
  auto& camera = scene.camera;
  if (!camera.target) camera.target = centre;
  const double halfFov = camera.fovDeg * std::numbers::pi / 360.0;
  if (!camera.eye) {
    // Frame the bounding sphere, looking down -z with +y up.
    const double distance = camera.projection == Projection::kPerspective ? 1.05 * radius / std::sin(halfFov) : 2.0 * radius;
    camera.eye = *camera.target + glm::dvec3(0.0, 0.0, distance);
  }
  if (!camera.orthoHeight) camera.orthoHeight = 2.1 * radius;
  const glm::dvec3 view = *camera.target - *camera.eye;
  if (glm::length(view) == 0.0) fail("camera: eye and target coincide");
  if (glm::length(glm::cross(view, camera.up)) <= 1e-12 * glm::length(view) * glm::length(camera.up)) {
    fail("camera: up is parallel to the viewing direction");
  }
}

}  // namespace voltra
