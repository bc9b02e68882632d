#include "render/raycast_params.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace voltra::render {
shader::RaycastParams makeRaycastParams(const ParamsInputs& in) {
  const Scene& scene = *in.scene;
  const RayGeometry& g = *in.geometry;
  shader::RaycastParams p{};
  p.rayOrigin = glm::vec3(g.shiftedOrigin);
  p.originShift = float(g.shift);
  p.forward = glm::vec3(g.forward);
  p.right = glm::vec3(g.right);
  p.up = glm::vec3(g.up);
  p.shiftedForward = glm::vec3(g.shift * g.forward);
  p.shiftedRight = glm::vec3(g.shift * g.right);
  p.shiftedUp = glm::vec3(g.shift * g.up);
  p.forwardWorld = glm::vec3(g.frame.forward);
  p.rightWorld = glm::vec3(g.frame.right);
  p.upWorld = glm::vec3(g.frame.up);
  const glm::dvec2 pixels(scene.image.width, scene.image.height);
  p.pixelPitch = glm::vec2(2.0 * g.frame.halfExtent / pixels);
  p.imageCentre = glm::vec2(0.5 * pixels);
  p.imageSize = glm::ivec2(scene.image.width, scene.image.height);
  p.tileCount = 0;  // RaycastPass::setFrame

  p.volumeDims = in.bricks->volumeDims;
  p.brickSize = in.bricks->brickSize;
  p.brickGrid = in.bricks->grid;
  p.apron = float(in.bricks->apron);
  p.atlasSlotExtent = in.atlas->slotExtent;
  p.inverseAtlasSize = glm::vec3(1.0 / glm::dvec3(in.atlas->extent()));
  p.cropLo = glm::vec3(in.crop.lo);
  p.cropHi = glm::vec3(in.crop.hi);
  p.keptValues = glm::vec2(in.keep.kept);
  p.selectedValues = glm::vec2(in.keep.selected);
  p.keepAxis = in.keep.axis;
  if (in.selection) {
    p.selectionOrigin = glm::vec3(in.selection->origin());
    p.selectionInverseExtent = glm::vec3(1.0 / glm::dvec3(in.selection->extent()));
  }
  if (const NeighbourhoodHighlight* tint = scene.neighbourhoodHighlight(); tint && in.highlight) {
    p.highlightOrigin = glm::vec3(in.highlight->origin());
    p.highlightInverseExtent = glm::vec3(1.0 / glm::dvec3(in.highlight->extent()));
    p.highlightColor = glm::vec3(tint->color);
    p.highlightStrength = float(tint->strength);
  }

  p.stepWorld = float(g.stepWorld);
  p.voxelUnit = float(g.voxelUnit);
  p.earlyTermination = float(scene.earlyTermination.value_or(2.0));
  p.jitterSeed = scene.jitterSeed;

  p.windowScale = float(in.window.scale);
  p.windowLo = float(in.window.lo);
  p.isoValue = float(scene.iso);
  p.transferCoordinates = glm::vec2(in.lutCoordinates);
  p.preintegrationCoordinates = glm::vec2(in.preintegrationCoordinates);
  p.gradientOpacityScale = float(scene.gradientOpacity);

  p.gradientScale = float(in.gradientDecode.x);
  p.gradientBias = float(in.gradientDecode.y);
  for (int row = 0; row < 3; ++row) {
    p.gradientToWorld[row] = glm::vec3(g.gradientToWorld[0][row], g.gradientToWorld[1][row], g.gradientToWorld[2][row]);
  }

  p.lightWorld = glm::vec3(scene.light.direction);
  p.ambient = float(scene.shading.ka);
  p.diffuse = float(scene.shading.kd);
  p.specular = float(scene.shading.ks);
  p.shininess = float(scene.shading.shininess);
  p.background = glm::vec4(scene.image.background);

  if (in.ramps) {
    const TransferRamps& ramps = *in.ramps;
    if (std::max(ramps.alpha.size(), ramps.color.size()) > std::size_t(shader::kMaxRamps)) {
      fail("transfer function of ", std::max(ramps.alpha.size(), ramps.color.size()), " ramps; the shader takes ",
           shader::kMaxRamps);
    }
    p.transferBase = glm::vec4(ramps.base);
    for (std::size_t i = 0; i < ramps.alpha.size(); ++i) {
      const TransferRamp& r = ramps.alpha[i];
      p.alphaRamps[i] = {float(r.start), float(r.rate), float(r.bias), float(r.delta.a)};
    }
    for (std::size_t i = 0; i < ramps.color.size(); ++i) {
      const TransferRamp& r = ramps.color[i];
      p.colorRamps[i] = {float(r.start), float(r.rate), float(r.bias), glm::vec3(glm::dvec3(r.delta))};
    }
  }
  return p;
}

}  // namespace voltra::render
