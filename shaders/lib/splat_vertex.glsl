// The splat's vertex stage: the voxel's centre projected as the raycaster projects it, its
// point size, and its colour and opacity per voxel unit from the transfer function,
// Blinn-Phong shaded with its stored gradient as the raycaster shades a sample (colour
// constant over the sprite). C++ twin: engine/reference/splat_reference.cpp (referenceSplats).
#ifndef VOLTRA_LIB_SPLAT_VERTEX_GLSL
#define VOLTRA_LIB_SPLAT_VERTEX_GLSL

#include "shared/geometry_params.h"
#include "lib/projection.glsl"
#include "lib/shading.glsl"
#include "lib/splat.glsl"

ivec3 voxelCoordinates(uint voxel, ivec3 dims) {
  uint x = voxel % uint(dims.x);
  uint rest = voxel / uint(dims.x);
  return ivec3(x, rest % uint(dims.y), rest / uint(dims.y));
}

vec3 indexToWorldPoint(GeometryParams params, vec3 p) {
  return params.volumeOrigin + params.indexToWorld[0] * p.x + params.indexToWorld[1] * p.y + params.indexToWorld[2] * p.z;
}

struct SplatVertex {
  vec4 clip;
  float pointSize;
  float depth;
  vec4 color;  // premultiplied
};

// The world position of a voxel's centre.
vec3 voxelCentre(GeometryParams params, uint voxel) {
  return indexToWorldPoint(params, vec3(voxelCoordinates(voxel, params.volumeDims)) + 0.5);
}

// `world`: the splat's centre (the voxel's, or its place on a trajectory); `classified`: the
// transfer table's colour and opacity per voxel unit at the voxel's value.
SplatVertex splatVertex(GeometryParams params, vec3 world, vec3 gradient, vec4 classified, bool perspective,
                        bool shading, bool headlight, int shininessPower) {
  ProjectedPoint projected = projectPoint(world, params.eye, params.forward, params.right, params.up,
                                          params.halfExtent, params.imageSize, perspective);
  SplatVertex v;
  // A point whose centre lies outside the image is drawn whole by some devices (lavapipe)
  // and not at all by others: voltra never draws it, moving it behind the near plane.
  bool centreInside = all(lessThanEqual(abs(projected.clip.xy), vec2(projected.clip.w))) && projected.clip.w > 0.0;
  v.clip = centreInside ? projected.clip : vec4(0.0, 0.0, -1.0, 1.0);
  v.depth = projected.depth;
  v.pointSize = splatPointSize(projected.pixelsPerWorldUnit * params.voxelUnit, params.pointScale, params.pointSizeMin,
                               params.pointSizeMax, params.pointSizeGranularity);
  vec3 color = classified.rgb;
  if (shading) {
    vec3 view = perspective ? normalize(params.eye - world) : -params.forward;
    Lighting lighting = rayLighting(view, headlight, params.lightWorld);
    vec3 g = vec3(dot(params.gradientToWorld[0], gradient), dot(params.gradientToWorld[1], gradient),
                  dot(params.gradientToWorld[2], gradient));
    vec2 terms = blinnPhongTerms(g, length(gradient) > params.zeroGradient, lighting.view, lighting.light,
                                 lighting.halfway, vec4(params.ambient, params.diffuse, params.specular, params.shininess),
                                 shininessPower);
    color = shadeColor(color, terms);
  }
  v.color = vec4(color * classified.a, classified.a);
  return v;
}

#endif
