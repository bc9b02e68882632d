// A stack: n splats of one colour at one place (arrived voxels of one 2D-histogram bin and
// value, plan/splat_stacks.hpp) drawn as one point. Over each other, n splats of opacity
// alpha = a f leave 1 - (1 - alpha)^n of the colour's straight RGB, add n alpha (and n alpha d)
// to the sums and multiply the revealage by (1 - alpha)^n; the stack writes exactly that.
// C++ twin: engine/reference/splat_stack.hpp.
#ifndef VOLTRA_LIB_SPLAT_STACK_GLSL
#define VOLTRA_LIB_SPLAT_STACK_GLSL

// ln(1 - x) and 1 - e^y without the cancellation of the plain forms (Kahan's and
// Goldberg's compensations): a splat's alpha at its footprint's rim is ~1e-6, and
// 1 - (1 - x)^n would keep a few bits of it. `precise` keeps the compiler from folding them.
float logOneMinus(float x) {
  precise float u = 1.0 - x;
  precise float d = u - 1.0;
  return d == 0.0 ? -x : log(u) * (-x / d);
}

float oneMinusExp(float y) {
  precise float u = exp(y);
  precise float d = u - 1.0;
  if (d == 0.0) return -y;
  if (d == -1.0) return 1.0;
  return -d * (y / log(u));
}

struct StackFragment {
  vec4 over;       // premultiplied: what n splats blended over each other leave
  float alphaSum;  // n alpha: the moments' and the weighted sum's share
};

// `splat`: one splat's premultiplied colour times its footprint (lib/splat_fragment.glsl).
StackFragment stackFragment(vec4 splat, float count) {
  StackFragment s;
  float alpha = splat.a;
  if (alpha <= 0.0) {
    s.over = vec4(0.0);
    s.alphaSum = 0.0;
    return s;
  }
  float covered = alpha >= 1.0 ? 1.0 : oneMinusExp(count * logOneMinus(alpha));
  s.over = vec4(splat.rgb * (covered / alpha), covered);
  s.alphaSum = count * alpha;
  return s;
}

#endif
