// A stack of n equal splats in closed form (reference/splat_stack.hpp, the twin of
// shaders/lib/splat_stack.glsl) against the n splats blended one by one, over, added and
// multiplied as the geometry layer's attachments blend them, in double.
#include <gtest/gtest.h>

#include "reference/geometry_layer.hpp"
#include "reference/splat_stack.hpp"

namespace voltra::reference {
namespace {

TEST(SplatStack, ClosedFormIsItsSplatsBlendedOneByOne) {
  const glm::dvec4 under(0.1, 0.3, 0.2, 0.4);  // premultiplied, what the layer held before
  const double depth = 7.5, depthScale = 20.0;
  for (const double alpha : {1e-9, 1e-6, 3e-3, 0.2, 0.9, 1.0}) {
    for (const int n : {1, 2, 7, 100, 4096}) {
      const glm::dvec4 splat(0.8 * alpha, 0.5 * alpha, 0.1 * alpha, alpha);
      glm::dvec4 over = under;
      glm::dvec2 moments(0.0);
      glm::dvec4 weighted(0.0);
      double revealage = 1.0;
      for (int i = 0; i < n; ++i) {
        over = splat + (1.0 - splat.a) * over;
        moments += glm::dvec2(splat.a * depth, splat.a);
        weighted += splat * oitWeight(depth, depthScale, splat.a);
        revealage *= 1.0 - splat.a;
      }
      const StackFragment stack = stackFragment(splat, n);
      const glm::dvec4 closed = stack.over + (1.0 - stack.over.a) * under;
      SCOPED_TRACE(testing::Message() << "alpha " << alpha << ", n " << n);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(closed[c], over[c], 1e-12 * n) << c;
      EXPECT_NEAR(stack.alphaSum * depth, moments.x, 1e-12 * moments.x);
      EXPECT_NEAR(stack.alphaSum, moments.y, 1e-12 * moments.y);
      // The OIT layer: n weighted colours added, the revealage times the stack's transmittance.
      EXPECT_NEAR(n * oitWeight(depth, depthScale, splat.a) * splat.a, weighted.a, 1e-12 * weighted.a);
      EXPECT_NEAR(1.0 - stack.over.a, revealage, 1e-12);
    }
  }
}

}  // namespace
}  // namespace voltra::reference
