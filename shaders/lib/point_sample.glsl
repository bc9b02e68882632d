// A sample at any point of the volume, outside the marches' runs (the first and last
// samples of a ray, isosurface refinement): its brick's page entry, then the atlas.
// C++ twin: engine/reference/sampling.hpp (VolumeSampler::value: the same reconstruction
// without bricks).
#ifndef VOLTRA_LIB_POINT_SAMPLE_GLSL
#define VOLTRA_LIB_POINT_SAMPLE_GLSL

#include "shared/raycast_params.h"
#include "lib/brick_sampling.glsl"
#include "lib/raycast_inputs.glsl"
#include "lib/raycast_variant.glsl"

struct PointSample {
  vec4 value;     // the atlas texel (atlasSample)
  vec3 coord;     // where it was read, in atlasUnit()
  uvec4 entry;    // its brick's page entry
  bool resident;  // false for a skipped brick (value is then not meaningful)
};

PointSample sampleAtPoint(RaycastParams params, vec3 p) {
  // A hybrid split's crop: reconstruction ends at its faces (lib/brick_walk.glsl, cropped).
  if (kCrop) p = clamp(p, params.cropLo + 0.5, params.cropHi - 0.5);
  PointSample s;
  ivec3 brick = brickOfPoint(params, p);
  s.entry = pageEntry(brick);
  s.coord = (p + atlasOffset(params, s.entry, brick, kWholeVolumeAtlas)) * atlasUnit();
  s.value = atlasSample(s.coord);
  s.resident = s.entry.x != kPageNotResident;
  return s;
}

#endif
