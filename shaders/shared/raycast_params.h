// Everything the raycaster reads per frame, written once per frame by the renderer
// (engine/render/raycast_params.cpp) and read by shaders/raycast.comp, with the constants
// both sides share: blend modes, gradient sources, bindings, specialization constant ids.
#ifndef VOLTRA_SHARED_RAYCAST_PARAMS_H
#define VOLTRA_SHARED_RAYCAST_PARAMS_H

#include "shared/bridge.h"

VOLTRA_SHARED_BEGIN

// Blend modes (specialization constant kMode).
VOLTRA_CONST(int, kModeComposite, 0)
VOLTRA_CONST(int, kModeMip, 1)
VOLTRA_CONST(int, kModeMinip, 2)
VOLTRA_CONST(int, kModeAverage, 3)
VOLTRA_CONST(int, kModeAdditive, 4)
VOLTRA_CONST(int, kModeIsosurface, 5)

// Where the shading gradient comes from (kGradientSource).
VOLTRA_CONST(int, kGradientNone, 0)
VOLTRA_CONST(int, kGradientStored, 1)     // value atlas is RGBA: value + central differences
VOLTRA_CONST(int, kGradientOnTheFly, 2)   // six extra fetches per sample, apron of 2

// Classification order (kClassification).
VOLTRA_CONST(int, kClassificationPost, 0)           // classify interpolated values
VOLTRA_CONST(int, kClassificationPre, 1)            // interpolate classified voxels
VOLTRA_CONST(int, kClassificationPreintegrated, 2)  // classify slabs between samples

// Descriptor bindings of raycast.comp (set 0).
VOLTRA_CONST(uint, kBindingParams, 0)
VOLTRA_CONST(uint, kBindingAtlas, 1)        // value, value+gradient, or pre-classified RGBA
VOLTRA_CONST(uint, kBindingPageTable, 2)
VOLTRA_CONST(uint, kBindingTransferLut, 3)      // 1D, N entries
VOLTRA_CONST(uint, kBindingColor, 4)
VOLTRA_CONST(uint, kBindingRayInfo, 5)      // per pixel: termination depth, samples taken
VOLTRA_CONST(uint, kBindingGradientAtlas, 6)  // value+gradient when the atlas is pre-classified
VOLTRA_CONST(uint, kBindingPreintegrationTable, 7)  // 2D, N x N over (back, front) values
VOLTRA_CONST(uint, kBindingTiles, 8)        // the image tiles to run, x | y << 16 each (screen_tiles.hpp)
VOLTRA_CONST(uint, kBindingCornerAtlas8, 9)   // the value atlas as cell corners (kSpecCornerBits 8), rgba16ui image
VOLTRA_CONST(uint, kBindingCornerAtlas16, 10)  // the same with 16-bit corners (kSpecCornerBits 16), rgba32ui image
VOLTRA_CONST(uint, kBindingLayerColor, 11)     // the geometry layer's premultiplied colour (kSpecGeometryLayer)
VOLTRA_CONST(uint, kBindingLayerMoments, 12)   // its depth moments: sum of alpha depth, sum of alpha
VOLTRA_CONST(uint, kBindingHighlightMask, 13)  // the neighbourhood to highlight, R8 over its box (kSpecHighlight)
VOLTRA_CONST(uint, kBindingSelectionMask, 14)  // animation.select's sphere and box, R8 over their box (kSpecSelectionMask)

// Specialization constant ids (0..2 are the local size).
VOLTRA_CONST(uint, kSpecMode, 10)
VOLTRA_CONST(uint, kSpecShading, 11)
VOLTRA_CONST(uint, kSpecGradientSource, 12)
VOLTRA_CONST(uint, kSpecJitter, 13)
VOLTRA_CONST(uint, kSpecSkipping, 14)
VOLTRA_CONST(uint, kSpecClassification, 15)
VOLTRA_CONST(uint, kSpecGradientOpacity, 16)
VOLTRA_CONST(uint, kSpecPerspective, 17)
VOLTRA_CONST(uint, kSpecHeadlight, 18)
VOLTRA_CONST(uint, kSpecEarlyTermination, 19)
VOLTRA_CONST(uint, kSpecExactTransfer, 20)   // composite, post: ramps instead of the table
VOLTRA_CONST(uint, kSpecAlphaRamps, 21)      // unrolled ramp counts (capacities: 0, 1, 2, 4, 8)
VOLTRA_CONST(uint, kSpecColorRamps, 22)
VOLTRA_CONST(uint, kSpecStepExponent, 23)    // step ratio 2^e of the exact step opacity
VOLTRA_CONST(uint, kSpecShininessPower, 24)  // integer shininess in [1, 255], or 0 (pow)
VOLTRA_CONST(uint, kSpecOccupancyParts, 25)  // page entries hold two occupancy parts, else one box
VOLTRA_CONST(uint, kSpecCornerBits, 26)      // values come from a corner atlas of 8- or 16-bit corners (0: none)
VOLTRA_CONST(uint, kSpecWholeVolumeAtlas, 27)  // one atlas slot holds the whole volume
VOLTRA_CONST(uint, kSpecGeometryLayer, 28)     // splats and lines inserted into the march at their depth
VOLTRA_CONST(uint, kSpecCrop, 29)              // rays see the crop box only, reconstruction clamped to it
VOLTRA_CONST(uint, kSpecKeep, 30)              // a transition's split by value (kKeep*)
VOLTRA_CONST(uint, kSpecHighlight, 31)         // the neighbourhood's samples tinted (lib/highlight.glsl)
VOLTRA_CONST(uint, kSpecSelectionMask, 32)     // a transition's split tests animation.select's sphere or box

// What a transition's raycast keeps in the grid (kSpecKeep, lib/transition_keep.glsl):
// nothing removed, samples by windowed intensity, by gradient magnitude, or by their
// index-space coordinate (a coordinate delay with a selection, which the crop cannot draw).
VOLTRA_CONST(int, kKeepAll, 0)
VOLTRA_CONST(int, kKeepByIntensity, 1)
VOLTRA_CONST(int, kKeepByGradient, 2)
VOLTRA_CONST(int, kKeepByCoordinate, 3)

// Ramps of the exact transfer function (engine/volume/transfer_ramps.hpp).
VOLTRA_CONST(int, kMaxRamps, 8)

// Page table entry (a uvec4 per brick, x fastest over the brick grid):
//  x: 0 for a brick that is not resident (skipped), else kPageResident | the slot's
//     coordinates in the atlas grid, 10 bits per axis (x lowest). Packed coordinates
//     rather than a slot index: unpacking an index takes integer divisions, which 8-wide
//     CPU code does lane by lane (measured on lavapipe: 10% of the bench's unshaded frame);
//  y, z, w: composite, bricks up to 64 voxels: the brick's two occupancy parts
//     (engine/volume/empty_space.hpp), twelve bytes from the low byte of y: lo xyz and hi
//     xyz of the first part, then of the second, in half voxels from the brick origin;
//  y, z: composite, larger bricks (kOccupancyParts false): the parts' bounding box (lo,
//     hi) in half voxels from the brick origin, 10 bits per axis;
//  y, z: MIP and MinIP: the brick's largest and smallest stored value (float bits), for
//     skipping bricks that cannot beat a ray's current extreme;
//  w: isosurface: bit 0 set when a skipped brick lies above the iso value.
VOLTRA_CONST(uint, kPageNotResident, 0u)
VOLTRA_CONST(uint, kPageResident, 0x80000000u)
VOLTRA_CONST(uint, kPageAboveIso, 1u)

// One ramp of the exact transfer function (engine/volume/transfer_ramps.hpp): a windowed
// value w adds delta * clamp((w - start) * rate + bias, 0, 1).
struct AlphaRamp {
  float start;
  float rate;
  float bias;
  float delta;
};
struct ColorRamp {
  float start;
  float rate;
  float bias;
  vec3 delta;
};

// Read with the scalar block layout (GL_EXT_scalar_block_layout, the device's
// scalarBlockLayout feature): members sit at C++'s offsets with glm's types, so the fields
// are named and grouped by meaning, with no padding rules to follow.
// tests/unit/raycast_params_layout_test.cpp holds the offsets to glslang's reflection.
struct RaycastParams {
  // Camera rays (lib/ray.glsl, scene/ray_geometry.hpp). Rays start `originShift` world units
  // along themselves from the eye, just before the volume, so that a far camera loses no
  // precision in float (the CPU computes the shifted origins in double). t and depths stay
  // measured from the eye. Directions are in index units per world unit.
  vec3 rayOrigin;       // index space: the eye (perspective) or image-plane centre (orthographic), shifted
  float originShift;    // world units
  vec3 forward;
  vec3 right;
  vec3 up;
  vec3 shiftedForward;  // originShift * forward (the perspective origin's correction)
  vec3 shiftedRight;    // originShift * right
  vec3 shiftedUp;       // originShift * up
  vec3 forwardWorld;    // unit, world space
  vec3 rightWorld;
  vec3 upWorld;
  vec2 pixelPitch;      // on the image plane: 2 x half extent / pixels (tan(fov/2) or world units)
  vec2 imageCentre;     // width / 2, height / 2 in pixels
  ivec2 imageSize;      // pixels
  uint tileCount;       // tiles in the tile list (one workgroup each)

  // The volume, its bricks and their atlas (lib/brick_sampling.glsl, volume/bricking.hpp).
  ivec3 volumeDims;     // voxels
  int brickSize;        // voxels per side
  ivec3 brickGrid;      // bricks per axis
  float apron;          // voxels of neighbours around each brick in its slot
  ivec3 atlasSlotExtent;  // texels of one slot (a brick and two aprons, or the whole volume's)
  vec3 inverseAtlasSize;  // 1 / atlas extent in texels
  // A hybrid split's crop (kSpecCrop): the box [cropLo, cropHi] of index space the raycaster
  // renders, values reconstructed as if the volume ended at its faces.
  vec3 cropLo;
  vec3 cropHi;
  // A transition's split (kSpecKeep): a sample stays where its value v lies in
  // [keptValues.x, keptValues.y) or it lies outside the selection: its windowed intensity
  // outside [selectedValues.x, selectedValues.y], or (kSpecSelectionMask) the selection's
  // mask below 1/2 at its point, read at (p - selectionOrigin) * selectionInverseExtent. v is
  // the windowed intensity, the gradient magnitude in windowed units per voxel unit, or the
  // index-space coordinate p[keepAxis]. Infinite bounds where a side is open.
  vec2 keptValues;
  vec2 selectedValues;
  int keepAxis;
  vec3 selectionOrigin;
  vec3 selectionInverseExtent;
  // Linking (kSpecHighlight, lib/highlight.glsl): the neighbourhood's mask covers index space
  // from highlightOrigin, read at (p - highlightOrigin) * highlightInverseExtent; a sample's
  // colour moves towards highlightColor by highlightStrength times the mask there.
  vec3 highlightOrigin;
  vec3 highlightInverseExtent;
  vec3 highlightColor;
  float highlightStrength;

  // Sampling (lib/ray_samples.glsl).
  float stepWorld;      // world units
  float voxelUnit;      // world length of one voxel unit (the smallest spacing)
  float earlyTermination;  // opacity at which a ray stops (2: never)
  uint jitterSeed;

  // Classification (lib/classification.glsl). windowed = clamp((s - windowLo) * windowScale, 0, 1).
  float windowScale;
  float windowLo;
  float isoValue;               // windowed
  vec2 transferCoordinates;     // windowed value -> transfer table coordinate: (scale, offset)
  vec2 preintegrationCoordinates;  // the same for the pre-integration table
  float gradientOpacityScale;   // opacity scale per windowed gradient unit (0: off)

  // Gradients (lib/gradient.glsl): stored g = encoded * gradientScale + gradientBias.
  float gradientScale;
  float gradientBias;
  vec3 gradientToWorld[3];      // rows of A^-T times the voxel unit: index-space -> world-space gradient

  // Shading (lib/shading.glsl).
  vec3 lightWorld;              // unit vector towards a directional light (unused for a headlight)
  float ambient;                // ka
  float diffuse;                // kd
  float specular;               // ks
  float shininess;
  vec4 background;              // rgba, straight alpha

  // Exact transfer function (lib/classification.glsl, classifyExact): f(w) = transferBase
  // plus the ramps; unused ramps are all 0.
  vec4 transferBase;            // rgba at and below the first point, alpha per unit voxel length
  AlphaRamp alphaRamps[kMaxRamps];
  ColorRamp colorRamps[kMaxRamps];
};

VOLTRA_SHARED_END

#endif
