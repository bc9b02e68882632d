// The CPU reference of the splat pass, in double: which voxels are splatted (as
// plan/splat_set decides, recomputed here from the volume; under splats.budget the hashed
// subset of plan/splat_subset.hpp, recomputed too), each projected as the raycaster
// projects, sized and rounded as the device rounds, shaded as a raycast sample, and drawn by
// Vulkan's point rules (the fragments whose pixel centres lie inside the point's square,
// gl_PointCoord from the centre, a point clipped by its centre) into a layer image, blended
// over, back to front, or by weighted blended OIT.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "reference/geometry_layer.hpp"
#include "scene/scene.hpp"
#include "volume/volume.hpp"

namespace voltra::reference {

// The device's point sizes (render/geometry_params.hpp, pointLimits).
struct PointRules {
  double minimum = 1.0;
  double maximum = 1.0;
  double granularity = 1.0;
};

struct ReferenceSplat {
  std::size_t voxel = 0;
  glm::dvec2 pixel{0.0};       // framebuffer coordinates of the centre
  double size = 1.0;           // pixels
  double unroundedSize = 1.0;  // before the rounding to the device's granularity
  double depth = 0.0;          // the raycaster's metric
  glm::dvec4 color{0.0};       // premultiplied, opacity per voxel unit
};

double splatPointSize(double projectedVoxelPixels, double scale, const PointRules& rules);
// Zero outside the sprite's inscribed circle (shaders/lib/splat.glsl).
double gaussianFootprint(glm::dvec2 pointCoord);

// The splats of the scene's splat region that survive clipping, in voxel index order.
std::vector<ReferenceSplat> referenceSplats(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                                            const PointRules& rules);

// How far, in pixels, flat splats' rasterization lies from a decision that float and double
// may take differently: an unrounded size from a rounding boundary, a pixel centre from a
// square's edge. Image tests of flat splats need it well above float's error. (A Gaussian is
// zero at its square's edges, and a size rounded the other way changes it by granularity / size.)
double rasterizationClearance(const Scene& scene, const std::vector<ReferenceSplat>& splats, const PointRules& rules);

// The layer the splats leave (colour resolved for OIT), in the scene's blend order.
LayerImage renderSplatLayer(const Scene& scene, const Volume& volume, const CameraSettings& camera,
                            const PointRules& rules);

// Compositing "over": the splats blended over a finished image (premultiplied RGBA per
// pixel), each fragment only where it lies in front of `depth` (the ray's termination).
void drawSplatsOver(const Scene& scene, const Volume& volume, const CameraSettings& camera, const PointRules& rules,
                    std::vector<glm::dvec4>& image, const std::vector<double>& depth);

}  // namespace voltra::reference
