#include "render/raycast_params.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace voltra::render {
namespace {

glm::vec4 toVec4(glm::dvec3 v, double w = 0.0) { return glm::vec4(glm::dvec4(v, w)); }

}  // namespace

shader::RaycastParams makeRaycastParams(const ParamsInputs& in) {
  const Scene& scene = *in.scene;
  const RayGeometry& g = *in.geometry;
  shader::RaycastParams p{};
  p.origin = toVec4(g.shiftedOrigin, g.shift);
  p.forward = toVec4(g.forward);
  p.right = toVec4(g.right);
  p.up = toVec4(g.up);
  p.shiftedForward = toVec4(g.shift * g.forward);
  p.shiftedRight = toVec4(g.shift * g.right);
  p.shiftedUp = toVec4(g.shift * g.up);
  p.forwardWorld = toVec4(g.frame.forward);
  p.rightWorld = toVec4(g.frame.right);
  p.upWorld = toVec4(g.frame.up);
  p.lightWorld = toVec4(scene.light.direction);
  for (int row = 0; row < 3; ++row) {
    p.gradientToWorld[row] = toVec4({g.gradientToWorld[0][row], g.gradientToWorld[1][row], g.gradientToWorld[2][row]});
  }
  const glm::dvec2 pixels(scene.image.width, scene.image.height);
  p.projection = glm::vec4(glm::dvec4(2.0 * g.frame.halfExtent / pixels, 0.5 * pixels));
  p.imageSize = glm::ivec4(scene.image.width, scene.image.height, 0, 0);
  p.volumeDims = glm::ivec4(in.bricks->volumeDims, 0);
  p.brickGrid = glm::ivec4(in.bricks->grid, in.bricks->brickSize);
  p.atlasSlots = glm::ivec4(in.atlas->slotExtent, 0);
  p.atlasInvSize = glm::vec4(glm::dvec4(1.0 / glm::dvec3(in.atlas->extent()), double(in.bricks->apron)));
  p.window = glm::vec4(glm::dvec4(in.window.scale, in.window.lo, in.gradientDecode.x, in.gradientDecode.y));
  p.sampling = glm::vec4(glm::dvec4(g.stepWorld, g.voxelUnit, scene.earlyTermination.value_or(2.0), scene.iso));
  p.shading = glm::vec4(glm::dvec4(scene.shading.ka, scene.shading.kd, scene.shading.ks, scene.shading.shininess));
  p.background = glm::vec4(scene.image.background);
  p.lut = glm::vec4(glm::dvec4(in.lutCoordinates, in.preintegrationCoordinates));
  p.modulation = glm::vec4(float(scene.gradientOpacity), 0.0f, 0.0f, 0.0f);
  p.seed = glm::uvec4(scene.jitterSeed, 0, 0, 0);
  if (in.ramps) {
    const TransferRamps& ramps = *in.ramps;
    if (std::max(ramps.alpha.size(), ramps.color.size()) > std::size_t(shader::kMaxRamps)) {
      fail("transfer function of ", std::max(ramps.alpha.size(), ramps.color.size()), " ramps; the shader takes ",
           shader::kMaxRamps);
    }
    p.transferBase = glm::vec4(ramps.base);
    for (std::size_t i = 0; i < ramps.alpha.size(); ++i) {
      const TransferRamp& r = ramps.alpha[i];
      p.alphaRamps[i] = glm::vec4(glm::dvec4(r.start, r.rate, r.bias, r.delta.a));
    }
    for (std::size_t i = 0; i < ramps.color.size(); ++i) {
      const TransferRamp& r = ramps.color[i];
      p.colorRamps[i] = glm::vec4(glm::dvec4(r.start, r.rate, r.bias, 0.0));
      p.colorDeltas[i] = glm::vec4(glm::dvec4(glm::dvec3(r.delta), 0.0));
    }
  }
  return p;
}

}  // namespace voltra::render
