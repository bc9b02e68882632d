// The geometry layer's compute pass (shaders/layer_composite.comp, engine/render/
// layer_composite_pass.cpp): its bindings, specialization constants and push constants.
#ifndef VOLTRA_SHARED_LAYER_COMPOSITE_PARAMS_H
#define VOLTRA_SHARED_LAYER_COMPOSITE_PARAMS_H

#include "shared/bridge.h"

VOLTRA_SHARED_BEGIN

VOLTRA_CONST(uint, kLayerBindingColor, 0)      // the layer's colour, or OIT's accumulation
VOLTRA_CONST(uint, kLayerBindingRevealage, 1)  // OIT's revealage
VOLTRA_CONST(uint, kLayerBindingFrame, 2)      // the frame's colour target
VOLTRA_CONST(uint, kLayerBindingTiles, 3)      // the tiles to run, x | y << 16 each

VOLTRA_CONST(uint, kLayerSpecResolve, 10)      // the layer is OIT's accumulation and revealage
VOLTRA_CONST(uint, kLayerSpecTarget, 11)       // kLayerTarget*

// Where the (resolved) layer goes: back into the layer (for the raycaster to read), over the
// background (pixels no ray ran for), or over the frame's colour (compositing "over").
VOLTRA_CONST(int, kLayerTargetLayer, 0)
VOLTRA_CONST(int, kLayerTargetOverBackground, 1)
VOLTRA_CONST(int, kLayerTargetOverFrame, 2)

struct LayerCompositeConstants {
  vec4 background;  // straight RGBA
  ivec2 imageSize;
  uint tileCount;
  uint pad;
};

VOLTRA_SHARED_END

#endif
