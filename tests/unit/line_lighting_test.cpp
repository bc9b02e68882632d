// The corrected Zoeckler terms against a brute-force maximum over each line's normals: the
// diffuse sqrt(1 - (L.T)^2) and the specular sqrt(1 - (L.T)^2) sqrt(1 - (V.T)^2) - (L.T)(V.T)
// for random tangents, lights and views; the thesis's printed sign (eq. 4.12) fails it.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "reference/line_lighting.hpp"

namespace voltra {
namespace {

glm::dvec3 randomUnit(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
}

TEST(LineLighting, TermsAreTheMaximaOverTheLinesNormals) {
  std::mt19937 random(11);
  const ShadingSettings k{.enabled = true, .ka = 0.0, .kd = 1.0, .ks = 1.0, .shininess = 1.0};
  double printedWorst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 t = randomUnit(random), l = randomUnit(random), v = randomUnit(random);
    const glm::dvec2 brute = reference::bruteForceLineMaxima(t, l, v, 3600);
    const glm::dvec2 terms = reference::lineLightingTerms(t, l, v, k, 1.0);
    EXPECT_NEAR(terms.x, brute.x, 1e-5);
    EXPECT_NEAR(terms.y, std::max(brute.y, 0.0), 1e-5);
    const double lt = glm::dot(l, t), vt = glm::dot(v, t);
    const double printed = lt * vt - std::sqrt(1 - lt * lt) * std::sqrt(1 - vt * vt);
    printedWorst = std::max(printedWorst, std::abs(printed - brute.y));
  }
  EXPECT_GT(printedWorst, 1.0) << "eq. 4.12 as printed should be far off";
}

TEST(LineLighting, HeadlightPerpendicularToTheLineGivesTheFullHighlight) {
  const ShadingSettings k{.enabled = true, .ka = 0.1, .kd = 0.6, .ks = 0.3, .shininess = 8.0};
  const glm::dvec2 terms = reference::lineLightingTerms({1, 0, 0}, {0, 0, 1}, {0, 0, 1}, k, 1.0);
  EXPECT_DOUBLE_EQ(terms.x, 0.7);
  EXPECT_DOUBLE_EQ(terms.y, 0.3);
  // Along the light: L.N = 0 and no highlight, finite.
  const glm::dvec2 along = reference::lineLightingTerms({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, k, 2.0);
  EXPECT_DOUBLE_EQ(along.x, 0.1);
  EXPECT_DOUBLE_EQ(along.y, 0.0);
}

}  // namespace
}  // namespace voltra
