#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// The geometry layer's compute pass, over a list of tiles: resolves weighted blended OIT
// (accumulation and revealage into premultiplied colour), and composites the layer over the
// background where no ray ran, or over the frame's colour (compositing "over").

layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;

#include "shared/layer_composite_params.h"
#include "lib/compositing.glsl"
#include "lib/geometry_layer.glsl"
#include "lib/tiles.glsl"

layout(constant_id = kLayerSpecResolve) const bool kResolve = false;
layout(constant_id = kLayerSpecTarget) const int kTarget = kLayerTargetOverBackground;

layout(push_constant, scalar) uniform Constants { LayerCompositeConstants constants; };
layout(binding = kLayerBindingColor, rgba32f) uniform image2D layerColor;
layout(binding = kLayerBindingRevealage, r32f) uniform readonly image2D layerRevealage;
layout(binding = kLayerBindingFrame, rgba32f) uniform image2D frameColor;
layout(binding = kLayerBindingTiles, std430) readonly buffer Tiles { uint tiles[]; };

void main() {
  uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uint entry = tiles[min(group, max(constants.tileCount, 1u) - 1u)];
  ivec2 pixel = ivec2(tileOrigin(entry, group < constants.tileCount) + gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(pixel, constants.imageSize))) return;

  vec4 layer = imageLoad(layerColor, pixel);
  if (kResolve) layer = resolveOit(layer, imageLoad(layerRevealage, pixel).r);
  if (kTarget == kLayerTargetLayer) {
    imageStore(layerColor, pixel, layer);
  } else if (kTarget == kLayerTargetOverBackground) {
    imageStore(frameColor, pixel, overBackground(layer, constants.background));
  } else {
    vec4 under = imageLoad(frameColor, pixel);
    imageStore(frameColor, pixel, layer + (1.0 - layer.a) * under);
  }
}
