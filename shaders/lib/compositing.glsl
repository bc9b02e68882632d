// Front-to-back compositing (seed 004, eq. 4.9) with premultiplied colour, and the image's
// background under the result. C++ twin: engine/reference/compositing.hpp (compositeOver,
// overBackground).
#ifndef VOLTRA_LIB_COMPOSITING_GLSL
#define VOLTRA_LIB_COMPOSITING_GLSL

// C_out = C_in + (1 - A_in) C ;  A_out = A_in + (1 - A_in) A, for a premultiplied sample.
void compositeOver(inout vec4 accumulated, vec4 premultiplied) {
  accumulated += (1.0 - accumulated.a) * premultiplied;
}

// The background under a premultiplied colour: rgb = C + (1 - A) background.rgb background.a.
vec4 overBackground(vec4 premultiplied, vec4 background) {
  return premultiplied + (1.0 - premultiplied.a) * vec4(background.rgb * background.a, background.a);
}

#endif
