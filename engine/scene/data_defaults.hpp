// The defaults a scene takes from its data (docs/scene.md, "Defaults from the data"): what
// kind of data it is (CT in Hounsfield units, MR, a label map, constant), and from that the
// window, transfer function, interpolation, shading and iso value of each mode. Pure
// functions of the scene and the volume, tested without a GPU.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "volume/label_map.hpp"
#include "volume/volume.hpp"

namespace voltra {

// The window of CT data in Hounsfield units where nothing else sets one: from fat (-100) to
// dense bone (+1500), so that air is transparent, soft tissue faint under the ramp and bone
// bright.
constexpr glm::dvec2 kCtWindow{-100.0, 1500.0};

// What kind of data the volume holds, as far as its defaults care.
enum class DataKind {
  kGenerated,  // an exact test signal: full range, grey ramp, nothing read from statistics
  kConstant,   // every finite voxel holds one value (or none is finite): nothing to show
  kLabels,     // a label map (detected, or `labels: true`)
  kCt,         // CT in Hounsfield units: the header or a rescale says so, values reach -100
  kMr,         // MR: the header says so, or a scan in patient coordinates that is not CT
  kOther,      // anything else: a grey ramp over robust percentiles
};

struct DataDefaults {
  DataKind kind = DataKind::kOther;
  DataDescription description;
  std::vector<double> labels;  // kLabels: the distinct values, sorted
  std::string transferName;    // what the default transfer function is, for messages
  std::vector<std::string> warnings;
};

// Classifies the data and fills every key of `scene` it left unset (GivenKeys, window,
// labels) except the camera: window, transfer function, interpolation, shading, iso value,
// table size. `view`: the world direction the camera looks in (MIP windows are read from
// the volume's columns along it). Throws for `labels: true` on data that has no labels.
DataDefaults applyDataDefaults(Scene& scene, const Volume& volume, glm::dvec3 view);

// Whether composite data is shaded by default: it has surfaces (see data_defaults.cpp).
bool hasSurfaces(const Volume& volume, glm::dvec2 window);

// The name of a constant value for messages: "0", "NaN", "inf", ...
std::string constantValueName(const Volume& volume);

}  // namespace voltra
