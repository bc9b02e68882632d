// Generated test volumes, defined at voxel centres x = 2 (i + 0.5) / n - 1 in [-1, 1]^3
// (per axis), values in [0, 1]:
//   sphere          clamp(1 - |x| / 0.9, 0, 1): a cone-profile ball, radial gradients
//   marschner-lobb  Marschner and Lobb's test signal (alpha 0.25, f_M 6), the classic
//                   reconstruction benchmark (41^3 in the literature)
//   ramp            (x + 1) / 2 along x: linear in index space, exact under trilinear
//   constant        `value` everywhere (zero gradient)
//   blobs           Gaussian blobs in a spherical shell over a smooth background, the
//                   shape of ../shared/bench/make_volume.py (not its exact bytes)
// Integer types scale [0, 1] to their full range.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "volume/volume.hpp"

namespace voltra {

const std::vector<std::string>& generatorNames();

Volume generateVolume(const std::string& name, glm::ivec3 size, double value = 1.0,
                      VoxelType type = VoxelType::kFloat32);

// The continuous functions behind the generators, x in [-1, 1]^3 (analytic ground truth).
double marschnerLobb(glm::dvec3 x);
double sphereProfile(glm::dvec3 x);
double blobsField(glm::dvec3 x);

}  // namespace voltra
