// The optical model's opacity correction: opacity is per unit voxel length, and a segment
// `ratio` units long has opacity 1 - (1 - alpha)^ratio, computed without cancellation for
// tiny alpha or ratio. C++ twin: engine/volume/opacity.hpp (opacityForLength,
// opacityForPowerOfTwo).
#ifndef VOLTRA_LIB_OPACITY_GLSL
#define VOLTRA_LIB_OPACITY_GLSL

// log(1 + x) for x in (-1, 0], accurate for tiny |x| (Goldberg's trick: the rounding
// error of u = 1 + x cancels in log(u) * x / (u - 1)). `precise` keeps the compiler
// from folding (1 + x) - 1 into x.
float log1pAccurate(float x) {
  precise float u = 1.0 + x;
  precise float uMinusOne = u - 1.0;
  return uMinusOne == 0.0 ? x : log(u) * (x / uMinusOne);
}

// exp(y) - 1 for y <= 0, accurate for tiny |y| (Kahan's trick, same idea).
float expm1Accurate(float y) {
  if (y < -88.0) return -1.0;  // exp underflows; avoids log(0)
  precise float u = exp(y);
  precise float uMinusOne = u - 1.0;
  return uMinusOne == 0.0 ? y : uMinusOne * (y / log(u));
}

// 1 - (1 - alpha)^ratio: the opacity of a segment `ratio` times as long as the one
// `alpha` belongs to, without cancellation for tiny alpha or ratio.
float opacityForLength(float alpha, float ratio) {
  if (alpha >= 1.0) return ratio > 0.0 ? 1.0 : 0.0;
  return -expm1Accurate(ratio * log1pAccurate(-max(alpha, 0.0)));
}

// The same for ratio = 2^exponent, by square roots and products instead of a logarithm
// and an exponential (which cost about a third of a sample on lavapipe), without
// cancellation (b = 1 - alpha, and 1 - x^2 = (1 - x)(1 + x)):
//   exponent < 0:  alpha / prod_{j=1..-exponent} (1 + b^(2^-j))
//   exponent > 0:  alpha * prod_{j=0..exponent-1} (1 + b^(2^j))
// `exponent` is a specialization constant, so the loops unroll.
float opacityForPowerOfTwo(float alpha, int exponent) {
  alpha = clamp(alpha, 0.0, 1.0);
  float remaining = 1.0 - alpha;
  float result = alpha;
  if (exponent < 0) {
    float root = remaining;
    float denominator = 1.0;
    for (int j = 0; j < -exponent; ++j) {
      root = sqrt(root);
      denominator *= 1.0 + root;
    }
    result = alpha / denominator;
  } else {
    float power = remaining;
    for (int j = 0; j < exponent; ++j) {
      result *= 1.0 + power;
      power *= power;
    }
  }
  return result;
}

#endif
