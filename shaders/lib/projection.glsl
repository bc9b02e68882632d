// World points onto the raycaster's image: the clip position a point or line vertex is
// rasterized at (pixel centres land where the raycaster's rays for them start), its depth in
// the raycaster's metric (distance from the eye along the ray for perspective, from the eye
// plane along the view axis for orthographic), and the pixels one world unit covers there.
// C++ twin: engine/reference/projection.hpp (projectPoint).
#ifndef VOLTRA_LIB_PROJECTION_GLSL
#define VOLTRA_LIB_PROJECTION_GLSL

struct ProjectedPoint {
  vec4 clip;
  float depth;
  float pixelsPerWorldUnit;
};

// halfExtent: tan(fov/2) (times the aspect for x) for perspective, world units for
// orthographic; imageSize in pixels. Points behind the eye (or its plane) are clipped.
ProjectedPoint projectPoint(vec3 world, vec3 eye, vec3 forward, vec3 right, vec3 up, vec2 halfExtent, vec2 imageSize,
                            bool perspective) {
  vec3 d = world - eye;
  float z = dot(d, forward);
  vec2 plane = vec2(dot(d, right) / halfExtent.x, -dot(d, up) / halfExtent.y);
  ProjectedPoint p;
  if (perspective) {
    // clip / w = plane / z: the image-plane point of the ray through `world`.
    p.clip = vec4(plane, 0.0, z);
    p.depth = length(d);
    p.pixelsPerWorldUnit = imageSize.y / (2.0 * halfExtent.y * z);
  } else {
    p.clip = vec4(plane, z >= 0.0 ? 0.5 : -1.0, 1.0);
    p.depth = z;
    p.pixelsPerWorldUnit = imageSize.y / (2.0 * halfExtent.y);
  }
  return p;
}

#endif
