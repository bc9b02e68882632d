// The viewer's camera moves as pure functions of a resolved camera (eye, target and up
// set): orbit about the target, pan in the image plane, zoom, the six axis views. The
// mouse and keys (input_bindings.hpp) and scripted events both end here.
#pragma once

#include <optional>
#include <string_view>

#include "scene/scene.hpp"

namespace voltra::view {

// Azimuth turns about the camera's up axis through the target, elevation about its right
// axis; up turns with the eye, so the camera passes over the poles without flipping.
CameraSettings orbit(const CameraSettings& camera, double azimuthDeg, double elevationDeg);

// Moves eye and target together by `shift` times the view's height at the target
// (x along right, y along up): a mouse drag of the window's height pans one view height.
CameraSettings pan(const CameraSettings& camera, glm::dvec2 shift);

// factor > 1 comes closer: the eye's distance (perspective) or the ortho height is divided
// by it. Throws for a factor that is not positive and finite.
CameraSettings zoom(const CameraSettings& camera, double factor);

enum class AxisView { kPlusX, kMinusX, kPlusY, kMinusY, kPlusZ, kMinusZ };

// "+x": the eye on the +x side of the target at the camera's distance, looking along -x;
// up is `preferredUp` (the scene's start) unless that lies along the axis: then +y for the
// z views, +z for the others.
CameraSettings axisView(const CameraSettings& camera, AxisView view, glm::dvec3 preferredUp);

// "+x", "-x", ..., "-z"; nullopt for any other name.
std::optional<AxisView> parseAxisView(std::string_view name);

}  // namespace voltra::view
