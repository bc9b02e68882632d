// What the splat and line passes read: one record per splatted voxel (a vertex of the
// point list) and the frame's parameter block (camera, classification, lighting), written
// by engine/render/geometry_params.cpp and read by shaders/splat*.* and line*.* (scalar layout).
#ifndef VOLTRA_SHARED_GEOMETRY_PARAMS_H
#define VOLTRA_SHARED_GEOMETRY_PARAMS_H

#include "shared/bridge.h"

VOLTRA_SHARED_BEGIN

// Descriptor bindings of the splat and line shaders (set 0).
VOLTRA_CONST(uint, kGeometryBindingParams, 0)
VOLTRA_CONST(uint, kGeometryBindingTransfer, 1)   // 1D table of colour and opacity per voxel unit
VOLTRA_CONST(uint, kGeometryBindingRayInfo, 2)    // the raycast's termination depth (compositing "over")
VOLTRA_CONST(uint, kGeometryBindingTransition, 3) // a transition's t_a per departure position (float[])
VOLTRA_CONST(uint, kGeometryBindingHighlight, 4)  // a transition's neighbourhood mask (render/highlight_mask.hpp)

// Specialization constant ids of splat.vert / splat.frag and line.vert / line.frag.
VOLTRA_CONST(uint, kSplatSpecKernel, 0)        // 0 Gaussian, 1 flat
VOLTRA_CONST(uint, kGeometrySpecShading, 1)
VOLTRA_CONST(uint, kGeometrySpecHeadlight, 2)
VOLTRA_CONST(uint, kGeometrySpecPerspective, 3)
VOLTRA_CONST(uint, kGeometrySpecShininessPower, 4)
VOLTRA_CONST(uint, kGeometrySpecOutput, 5)        // kGeometryOutput*: what the fragment writes
VOLTRA_CONST(uint, kGeometrySpecLit, 6)           // lines: illuminated
VOLTRA_CONST(uint, kSplatSpecTrajectoryDegree, 7) // splats on Bezier trajectories of this degree; 0: at the grid
VOLTRA_CONST(uint, kSplatSpecHighlight, 8)        // transition splats of the neighbourhood tinted (lib/highlight.glsl)
VOLTRA_CONST(uint, kSplatSpecSubset, 9)           // splats.budget: a subset drawn (lib/splat_subset.glsl)

VOLTRA_CONST(int, kSplatKernelGaussian, 0)
VOLTRA_CONST(int, kSplatKernelFlat, 1)
// Fragment outputs: premultiplied colour and depth moments into the geometry layer; weighted
// blended OIT's accumulation, moments and revealage; or colour straight over the raycast,
// depth-tested against its termination depth.
VOLTRA_CONST(int, kGeometryOutputLayer, 0)
VOLTRA_CONST(int, kGeometryOutputOit, 1)
VOLTRA_CONST(int, kGeometryOutputOver, 2)

// One splat: the voxel's linear index (x fastest), its windowed value and its stored
// gradient (central differences, storage units per voxel, index space). 20 bytes.
struct SplatRecord {
  uint voxel;
  float windowed;
  float gradient[3];
};

// A transitioning splat's two ends and its place in the departure order (28 bytes), in
// the splat list's order, world coordinates: the origin (its grid position, or with weight
// states the blend of the start state) and the destination (the histogram position, or for
// a reverse transition its start there), and the departure position p of its level.
struct TransitionRecord {
  float origin[3];
  float destination[3];
  uint position;
};

// A stack of arrived splats (20 bytes, plan/splat_stacks.hpp): its members' shared
// destination (world), windowed value and the voxel of its first member (its highlight);
// how many members have arrived comes per frame in a buffer of its own.
struct StackRecord {
  float destination[3];
  float windowed;
  uint voxel;
};

struct GeometryParams {
  // Index space -> world: origin + indexToWorld * p (columns); the volume's dimensions.
  vec3 volumeOrigin;
  vec3 indexToWorld[3];
  ivec3 volumeDims;
  // The camera, as the raycaster's (scene/view_frame.hpp): world frame and the image plane.
  vec3 eye;
  vec3 forward;
  vec3 right;
  vec3 up;
  vec2 halfExtent;      // tan(fov/2) (times the aspect for x), or world units (orthographic)
  vec2 imageSize;       // pixels
  // Point size: clamp(pointScale x projected voxel unit, min, max), a multiple of granularity.
  float voxelUnit;      // world length of one voxel unit
  float pointScale;     // kernel factor x splats.size
  float pointSizeMin;
  float pointSizeMax;
  float pointSizeGranularity;
  // Classification and shading (as the raycaster's).
  vec2 transferCoordinates;  // windowed -> table coordinate
  vec3 gradientToWorld[3];   // rows
  vec3 lightWorld;
  float ambient;
  float diffuse;
  float specular;
  float shininess;
  float zeroGradient;        // below: no surface (kZeroGradient)
  // Weighted blended OIT: depths are divided by this before the weight (the volume's depth range).
  float depthScale;
  // Lines: the diffuse exponent of (L.N)^p.
  float diffuseExponent;
  // Transitions (kSplatSpecTrajectoryDegree > 0, lib/trajectory.glsl): the lift l n_h of the
  // destination's plane in world units, the volume's centre and the cubic's outward factor,
  // and whether the curve runs from the destination to the grid (reverse).
  vec3 liftWorld;
  vec3 volumeCentre;
  float outward;
  uint reverse;
  // Linking (kSplatSpecHighlight): the neighbourhood's mask over the voxels [highlightOrigin,
  // highlightOrigin + highlightExtent), the tint and its strength (as RaycastParams').
  ivec3 highlightOrigin;
  ivec3 highlightExtent;
  vec3 highlightColor;
  float highlightStrength;
  // A splat budget (kSplatSpecSubset): each splat drawn stands for this many voxels.
  float subsetExponent;
};

VOLTRA_SHARED_END

#endif
