// The viewer's camera moves as pure functions of a resolved camera (eye, target and up
// set): orbit about the target, pan in the image plane, zoom, the six axis views and the
// six patient views. The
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

// Views from the patient's sides, for data whose world axes are the patient's: every reader
// that knows the patient frame (DICOM, NIfTI, MGH, NRRD with an anatomical space, MetaImage,
// MINC) hands the volume over in LPS (+x left, +y posterior, +z superior; docs/io.md), so the
// direction matrix is already in the world and the sides are world axes.
enum class PatientView { kAnterior, kPosterior, kLeft, kRight, kSuperior, kInferior };

// The eye on the named side of the patient at the camera's distance from the target,
// looking at it. Up is superior for the anterior, posterior, left and right views and
// anterior for the superior and inferior ones. That gives the radiological conventions:
// from the front the patient's left is on the image's right (as facing the patient), and
// from the feet (inferior, the radiological axial view) likewise with anterior up.
CameraSettings patientView(const CameraSettings& camera, PatientView view);

// "anterior", "posterior", "left", "right", "superior", "inferior"; nullopt otherwise.
std::optional<PatientView> parsePatientView(std::string_view name);
std::string_view patientViewName(PatientView view);

}  // namespace voltra::view
