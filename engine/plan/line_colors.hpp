// The straight RGBA of each point of each polyline: the polyline's colour (else the lines'
// default), or with colour "by_value" the transfer function's colour at the volume's value
// there (trilinear between voxel centres, clamped at the border, windowed as the raycaster
// windows); alpha times `lines.opacity`. The test's twin: colorAtPoint in
// tests/gpu/line_test.cpp, through the reference's sampler.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra {

std::vector<std::vector<glm::dvec4>> linePointColors(const Scene& scene, const Volume& volume);

}  // namespace voltra
