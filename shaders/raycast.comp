#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// Direct volume raycaster: one invocation per pixel, front to back through the bricked
// volume, in the order of the CPU reference's traceRay (engine/reference/reference_renderer.cpp).
// This file binds the resources and defines the reads of lib/raycast_inputs.glsl over them;
// the algorithm is the library's, one concept per include. Everything a scene does not use
// is removed by specialization constants (lib/raycast_variant.glsl) before the driver compiles.

// The tile size is the workgroup size, a specialization constant; declared before the
// includes, since gl_WorkGroupSize (lib/tiles.glsl) means (1, 1, 1) until it is.
layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;

#include "shared/raycast_params.h"
#include "lib/raycast_variant.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/blend_modes.glsl"
#include "lib/brick_sampling.glsl"
#include "lib/brick_walk.glsl"
#include "lib/compositing.glsl"
#include "lib/gradient.glsl"
#include "lib/hash.glsl"
#include "lib/isosurface.glsl"
#include "lib/ray.glsl"
#include "lib/ray_ends.glsl"
#include "lib/ray_samples.glsl"
#include "lib/ray_state.glsl"
#include "lib/shading.glsl"
#include "lib/tiles.glsl"
#include "lib/voxel_mask.glsl"
#include "lib/whole_volume_march.glsl"

layout(binding = kBindingParams, scalar) uniform Params { RaycastParams params; };
layout(binding = kBindingAtlas) uniform sampler3D atlas;
// A storage buffer indexed by brick: no image layout to track, and the per-brick walk's
// frames measured the same as with a storage image (148-152 against 146-186 ms, bench
// unshaded, 32^3 bricks, a slot each).
layout(binding = kBindingPageTable, std430) readonly buffer PageTable { uvec4 pages[]; };
layout(binding = kBindingTransferLut) uniform sampler1D transferLut;
layout(binding = kBindingColor, rgba32f) uniform writeonly image2D colorImage;
layout(binding = kBindingRayInfo, rgba32f) uniform writeonly image2D rayInfoImage;
layout(binding = kBindingGradientAtlas) uniform sampler3D gradientAtlas;
layout(binding = kBindingPreintegrationTable) uniform sampler2D preintegrationTable;
layout(binding = kBindingTiles, std430) readonly buffer Tiles { uint tiles[]; };
// Storage images, not samplers: lavapipe's texelFetch looks up the mip level's offsets
// lane by lane, an image load does not (measured: the bench's unshaded frame 6% faster).
layout(binding = kBindingCornerAtlas8, rgba16ui) uniform readonly uimage3D cornerAtlas8;
layout(binding = kBindingCornerAtlas16, rgba32ui) uniform readonly uimage3D cornerAtlas16;
// Splats and lines, drawn before the raycast (compositing "in_ray"; 1x1 placeholders otherwise).
layout(binding = kBindingLayerColor, rgba32f) uniform readonly image2D layerColor;
layout(binding = kBindingLayerMoments, rg32f) uniform readonly image2D layerMoments;
layout(binding = kBindingHighlightMask) uniform sampler3D highlightMaskImage;
layout(binding = kBindingSelectionMask) uniform sampler3D selectionMaskImage;

// ---- The reads of lib/raycast_inputs.glsl ----

vec3 atlasUnit() { return kCornerAtlas ? vec3(1.0) : params.inverseAtlasSize; }

uvec4 pageEntry(ivec3 brick) { return pages[brick.x + params.brickGrid.x * (brick.y + params.brickGrid.y * brick.z)]; }

vec4 atlasSample(vec3 coord) {
  if (kCornerAtlas) {
    vec3 f;
    ivec3 cell = cornerCell(coord, f);
    uvec4 corners = kCornerBits == 8 ? imageLoad(cornerAtlas8, cell) : imageLoad(cornerAtlas16, cell);
    return vec4(cornersTrilinear(corners, f, kCornerBits), 0.0, 0.0, 0.0);
  }
  return textureLod(atlas, coord, 0.0);
}

vec3 atlasGradient(vec4 texel, vec3 coord) {
  if (kGradientSource == kGradientStored) {
    vec4 source = kPreclassified ? textureLod(gradientAtlas, coord, 0.0) : texel;
    return decodeStoredGradient(params, source.gba);
  }
  if (kGradientSource == kGradientOnTheFly && kCornerAtlas) {
    // Central differences of the reconstructed field one voxel (texel) on either side:
    // gradientOnTheFly's, from the corner atlas.
    float dx = atlasSample(coord + vec3(1.0, 0.0, 0.0)).r - atlasSample(coord - vec3(1.0, 0.0, 0.0)).r;
    float dy = atlasSample(coord + vec3(0.0, 1.0, 0.0)).r - atlasSample(coord - vec3(0.0, 1.0, 0.0)).r;
    float dz = atlasSample(coord + vec3(0.0, 0.0, 1.0)).r - atlasSample(coord - vec3(0.0, 0.0, 1.0)).r;
    return 0.5 * vec3(dx, dy, dz);
  }
  if (kGradientSource == kGradientOnTheFly) {
    return kPreclassified ? gradientOnTheFly(gradientAtlas, coord, params.inverseAtlasSize)
                          : gradientOnTheFly(atlas, coord, params.inverseAtlasSize);
  }
  return vec3(0.0);
}

vec4 transferTable(float windowed) { return textureLod(transferLut, transferCoordinate(params, windowed), 0.0); }

float highlightMask(vec3 p) {
  return textureLod(highlightMaskImage, maskCoordinate(p, params.highlightOrigin, params.highlightInverseExtent),
                    0.0).r;
}

float selectionMask(vec3 p) {
  return textureLod(selectionMaskImage, maskCoordinate(p, params.selectionOrigin, params.selectionInverseExtent),
                    0.0).r;
}

vec4 slabTable(float front, float back) {
  return textureLod(preintegrationTable, slabCoordinates(params, front, back), 0.0);
}

// This invocation's pixel: its group's tile of the list, its lane's place in the tile.
ivec2 invocationPixel() {
  uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uint entry = tiles[min(group, max(params.tileCount, 1u) - 1u)];
  return pixelInTile(tileOrigin(entry, group < params.tileCount));
}

// ---- The ray ----

void main() {
  ivec2 pixel = invocationPixel();
  if (any(greaterThanEqual(pixel, params.imageSize))) return;

  CameraRay camera = cameraRay(params, pixel, kPerspective);
  vec3 inverseDirection = safeInverse(camera.direction);
  // The volume's box, or a hybrid split's crop of it.
  vec3 boxLo = kCrop ? params.cropLo : vec3(0.0);
  vec3 boxHi = kCrop ? params.cropHi : vec3(params.volumeDims);
  vec2 span = intersectBox(camera.origin - boxLo, camera.direction, inverseDirection, boxHi - boxLo);
  float tEnter = max(span.x, 0.0);
  float rayLength = span.y - tEnter;
  RayState state = initialRayState(kMode);
  if (kGeometryLayer) {
    beginLayer(state, imageLoad(layerColor, pixel), imageLoad(layerMoments, pixel).xy, params.originShift + tEnter);
  }

  if (rayLength > 0.0) {
    MarchRay ray = MarchRay(camera.origin + tEnter * camera.direction, camera.direction, inverseDirection);
    float xi = kJitter ? jitterOffset(uvec2(pixel), params.jitterSeed) : 0.5;
    RaySamples s = raySamples(rayLength, params.stepWorld, xi);
    Lighting lighting = rayLighting(camera.viewWorld, kHeadlight, params.lightWorld);

    int firstRegular = accumulateHead(params, state, ray, s, lighting);
    int regularCount = s.segmentCount - 1;
    if (kWholeVolumeAtlas) {
      marchWholeVolume(params, state, ray, s, firstRegular, regularCount, lighting);
    } else {
      marchBricks(params, state, ray, s, firstRegular, regularCount, lighting);
    }
    accumulateLast(params, state, ray, s, lighting);

    finishRay(params, state, rayLength, span.y);
    if (kMode == kModeIsosurface && state.done) {
      float tHit = refineIsoHit(params, ray.p0, ray.direction, state.tSide, state.tHit, state.above);
      state.color = shadeIsoHit(params, pointAt(ray, tHit), lighting);
      state.depth = tHit;
    }
    if (kGeometryLayer && kMode == kModeComposite) insertLayerAtEnd(state);
    if (kGeometryLayer && kMode != kModeComposite) {
      bool shows = kMode == kModeIsosurface ? state.done : state.color.a > 0.0;
      float fromEntry = kMode == kModeAverage || kMode == kModeAdditive ? state.depth - tEnter : state.depth;
      layerByDepth(state, shows ? fromEntry : infinity());
    }
    if (kMode != kModeAverage && kMode != kModeAdditive && !isinf(state.depth)) state.depth += tEnter;
  }
  if (kGeometryLayer) insertLayerAtEnd(state);  // a ray that misses the volume shows the layer
  state.depth += params.originShift;  // from the eye, not from the shifted origin

  imageStore(colorImage, pixel, overBackground(state.color, params.background));
  imageStore(rayInfoImage, pixel, vec4(state.depth, state.samples, 0.0, 0.0));
}
