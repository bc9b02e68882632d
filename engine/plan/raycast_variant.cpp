#include "plan/raycast_variant.hpp"

#include <cmath>

#include "plan/transition_plan.hpp"

namespace voltra {
namespace {

// The shader's constants are the scene's enumerations: the variant passes them on as ints.
static_assert(int(BlendMode::kComposite) == shader::kModeComposite && int(BlendMode::kMip) == shader::kModeMip &&
              int(BlendMode::kMinip) == shader::kModeMinip && int(BlendMode::kAverage) == shader::kModeAverage &&
              int(BlendMode::kAdditive) == shader::kModeAdditive &&
              int(BlendMode::kIsosurface) == shader::kModeIsosurface);
static_assert(int(Classification::kPost) == shader::kClassificationPost &&
              int(Classification::kPre) == shader::kClassificationPre &&
              int(Classification::kPreintegrated) == shader::kClassificationPreintegrated);

int gradientSource(GradientMethod method) {
  return method == GradientMethod::kStored ? shader::kGradientStored : shader::kGradientOnTheFly;
}

}  // namespace

RaycastVariant raycastVariant(const Scene& scene, const TransferRamps* ramps) {
  RaycastVariant variant;
  variant.mode = int(scene.mode);
  const bool surfaceModes = scene.mode == BlendMode::kComposite || scene.mode == BlendMode::kIsosurface;
  variant.shading = surfaceModes && scene.shading.enabled;
  variant.gradientOpacity = scene.mode == BlendMode::kComposite && scene.gradientOpacity > 0.0;
  variant.keep = raycastKeepRule(scene);
  variant.highlight = scene.neighbourhoodHighlight() != nullptr;
  if (variant.shading || variant.gradientOpacity || variant.keep == shader::kKeepByGradient)
    variant.gradientSource = gradientSource(scene.gradient);
  const double shininess = scene.shading.shininess;
  if (variant.shading && shininess >= 1.0 && shininess <= 255.0 && shininess == std::floor(shininess)) {
    variant.shininessPower = int(shininess);
  }
  variant.jitter = scene.jitter;
  variant.skipping = scene.emptySpaceSkipping;
  variant.classification = int(scene.classification);
  variant.perspective = scene.camera.projection == Projection::kPerspective;
  variant.headlight = scene.light.type == LightType::kHeadlight;
  variant.earlyTermination = scene.earlyTermination.has_value();
  variant.tile = scene.tile;
  variant.geometryLayer = scene.hasGeometry() && scene.compositing == GeometryCompositing::kInRay;
  const bool coordinateDelay = scene.animation && scene.animation->delay.attribute != DelayAttribute::kIntensity &&
                               scene.animation->delay.attribute != DelayAttribute::kGradient;
  variant.crop = (scene.renderMode == RenderMode::kHybrid && scene.hybrid.index > 0) ||
                 (coordinateDelay && variant.keep != shader::kKeepByCoordinate);
  variant.selectionMask = scene.animation && scene.animation->select.positional();
  if (ramps) {
    variant.exactTransfer = true;
    variant.alphaRamps = rampCapacity(int(ramps->alpha.size()));
    variant.colorRamps = rampCapacity(int(ramps->color.size()));
    variant.stepExponent = ramps->stepExponent;
  }
  return variant;
}

}  // namespace voltra
