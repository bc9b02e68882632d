// Bezier curves against the Bernstein form (5.8), their ends bit for bit; the control
// polygons of D5 and their reversal; barycentric and mean value weights (D7) against
// their defining properties.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "anim/bezier.hpp"
#include "anim/polygon_weights.hpp"
#include "anim/trajectory.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

glm::dvec3 bernstein(const std::array<glm::dvec3, 4>& p, int n, double u) {
  glm::dvec3 sum(0.0);
  for (int i = 0; i <= n; ++i) {
    const double binomial = std::tgamma(n + 1.0) / (std::tgamma(i + 1.0) * std::tgamma(n - i + 1.0));
    sum += p[i] * binomial * std::pow(1.0 - u, n - i) * std::pow(u, i);
  }
  return sum;
}

// d/du of (5.8): n sum_i (P_(i+1) - P_i) B_i^(n-1)(u).
glm::dvec3 bernsteinTangent(const std::array<glm::dvec3, 4>& p, int n, double u) {
  glm::dvec3 sum(0.0);
  for (int i = 0; i < n; ++i) {
    const double binomial = std::tgamma(double(n)) / (std::tgamma(i + 1.0) * std::tgamma(double(n - i)));
    sum += double(n) * (p[i + 1] - p[i]) * binomial * std::pow(1.0 - u, n - 1 - i) * std::pow(u, i);
  }
  return sum;
}

std::array<glm::dvec3, 4> randomPoints(std::mt19937& random) {
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  std::array<glm::dvec3, 4> p;
  for (auto& point : p) point = {coordinate(random), coordinate(random), coordinate(random)};
  return p;
}

TEST(AnimBezier, DeCasteljauEqualsTheBernsteinFormAndItsDerivative) {
  std::mt19937 random(5);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = randomPoints(random);
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    for (int n = 1; n <= 3; ++n) {
      const CurvePoint<double> c = deCasteljau(p, n, u);
      EXPECT_LT(glm::length(c.position - bernstein(p, n, u)), 1e-11);
      EXPECT_LT(glm::length(c.tangent - bernsteinTangent(p, n, u)), 1e-10);
    }
  }
  EXPECT_THROW(deCasteljau(randomPoints(random), 4, 0.5), Error);
}

TEST(AnimBezier, EndsAreTheEndPointsBitForBitInFloatAndDouble) {
  std::mt19937 random(9);
  for (int trial = 0; trial < 500; ++trial) {
    const auto p = randomPoints(random);
    std::array<glm::vec3, 4> pf;
    for (int i = 0; i < 4; ++i) pf[i] = glm::vec3(p[i]);
    for (int n = 1; n <= 3; ++n) {
      EXPECT_EQ(deCasteljau(pf, n, 0.0f).position, pf[0]);
      EXPECT_EQ(deCasteljau(pf, n, 1.0f).position, pf[n]);
      EXPECT_EQ(deCasteljau(p, n, 0.0).position, p[0]);
      EXPECT_EQ(deCasteljau(p, n, 1.0).position, p[n]);
    }
  }
}

TEST(AnimTrajectory, ControlPointsFollowD5AndReverseRunsBackwards) {
  const glm::dvec3 g(2, 3, 4), c(5, 5, 5), local(0.25, 0.5, 0.0);
  glm::dmat4 placement(2.0);  // scale 2, then move to (20, 0, 1)
  placement[3] = glm::dvec4(20, 0, 1, 1);
  const glm::dvec3 h(20.5, 1.0, 1.0), lifted(20.5, 1.0, 1.0 + 2.0 * 1.5);
  const ControlPolygon cubic = controlPolygon(g, local, placement, c, {3, 1.5, 0.5}, false);
  EXPECT_EQ(cubic.points[0], g);
  EXPECT_EQ(cubic.points[1], g + 0.5 * (g - c));
  EXPECT_EQ(cubic.points[2], lifted);
  EXPECT_EQ(cubic.points[3], h);
  const ControlPolygon quadratic = controlPolygon(g, local, placement, c, {2, 1.5, 0.5}, false);
  EXPECT_EQ(quadratic.points[1], lifted);
  EXPECT_EQ(quadratic.points[2], h);
  const ControlPolygon back = controlPolygon(g, local, placement, c, {3, 1.5, 0.5}, true);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(back.points[i], cubic.points[3 - i]);
  // The reverse curve at u is the forward one at 1 - u.
  const double u = 0.3;
  EXPECT_LT(glm::length(deCasteljau(back.points, 3, u).position - deCasteljau(cubic.points, 3, 1 - u).position), 1e-12);
  const ControlPolygon line = controlPolygon(g, local, placement, c, {1, 1, 1}, true);
  EXPECT_EQ(line.points[0], h);
  EXPECT_EQ(line.points[1], g);
}

std::vector<glm::dvec2> randomConvexPolygon(std::mt19937& random, int n) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::vector<double> angles(n);
  for (double& a : angles) a = angle(random);
  std::sort(angles.begin(), angles.end());
  std::vector<glm::dvec2> polygon;
  for (double a : angles) polygon.push_back({3.0 + 2.0 * std::cos(a), -1.0 + 2.0 * std::sin(a)});
  return polygon;
}

TEST(AnimPolygonWeights, MeanValueWeightsSumToOneAndReproduceThePoint) {
  std::mt19937 random(21);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + trial % 6;
    const std::vector<glm::dvec2> polygon = randomConvexPolygon(random, n);
    // A random convex combination of the vertices lies inside.
    std::vector<double> mix(n);
    double total = 0.0;
    for (double& m : mix) total += m = std::uniform_real_distribution<double>(0.05, 1.0)(random);
    glm::dvec2 p(0.0);
    for (int i = 0; i < n; ++i) p += polygon[i] * (mix[i] / total);
    const std::vector<double> w = meanValueWeights(p, polygon);
    double sum = 0.0;
    glm::dvec2 reproduced(0.0);
    for (int i = 0; i < n; ++i) {
      EXPECT_GE(w[i], 0.0);
      sum += w[i];
      reproduced += w[i] * polygon[i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_LT(glm::length(reproduced - p), 1e-12);
    if (n == 3) {
      const glm::dvec3 b = barycentric(p, polygon[0], polygon[1], polygon[2]);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(w[i], b[i], 1e-12);
    }
  }
}

TEST(AnimPolygonWeights, VertexEdgeAndOutsideAreRobust) {
  const std::vector<glm::dvec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(meanValueWeights({2, 0}, square), (std::vector<double>{0, 1, 0, 0}));
  const std::vector<double> edge = meanValueWeights({2, 0.5}, square);  // a quarter of the way from (2,0) to (2,2)
  EXPECT_NEAR(edge[1], 0.75, 1e-15);
  EXPECT_NEAR(edge[2], 0.25, 1e-15);
  EXPECT_EQ(edge[0], 0.0);
  EXPECT_EQ(edge[3], 0.0);
  // Outside: the nearest boundary point (1.5, 0) of the point (1.5, -3).
  const std::vector<double> outside = meanValueWeights({1.5, -3}, square);
  EXPECT_NEAR(outside[0], 0.25, 1e-15);
  EXPECT_NEAR(outside[1], 0.75, 1e-15);
  // Outside beyond a corner: that vertex.
  const std::vector<double> corner = meanValueWeights({5, 5}, square);
  EXPECT_NEAR(corner[2], 1.0, 1e-15);
}

TEST(AnimPolygonWeights, BarycentricReproducesVerticesAndRejectsDegenerateTriangles) {
  const glm::dvec2 a(1, 1), b(4, 2), c(2, 5);
  EXPECT_EQ(barycentric(a, a, b, c), glm::dvec3(1, 0, 0));
  const glm::dvec3 mid = barycentric((a + b + c) / 3.0, a, b, c);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mid[i], 1.0 / 3.0, 1e-15);
  try {
    barycentric({0, 0}, {0, 0}, {1, 1}, {2, 2});
    FAIL() << "a degenerate triangle must be refused";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("degenerate triangle"), std::string::npos) << error.what();
  }
  EXPECT_THROW(meanValueWeights({0, 0}, std::vector<glm::dvec2>{{0, 0}, {1, 1}, {2, 2}}), Error);
  EXPECT_THROW(meanValueWeights({0, 0}, std::vector<glm::dvec2>{{0, 0}, {1, 1}}), Error);
}

TEST(AnimPolygonWeights, WeightStatesAreConvexOnVerticesEdgesAndOutside) {
  // A triangle takes (5.10) inside, exactly e_i within 1e-14 of a vertex, and the nearest
  // boundary point's weights outside, so every state is a convex combination.
  const std::vector<glm::dvec2> triangle{{1, 1}, {4, 2}, {2, 5}};
  const glm::dvec2 inside(2.2, 2.5);
  const glm::dvec3 l = barycentric(inside, triangle[0], triangle[1], triangle[2]);
  EXPECT_EQ(weightState(inside, triangle), (std::vector<double>{l.x, l.y, l.z}));
  EXPECT_EQ(weightState(triangle[1] + glm::dvec2(1e-15, 0), triangle), (std::vector<double>{0, 1, 0}));
  const std::vector<double> below = weightState({2.5, 0.0}, triangle);  // nearest the edge (1,1)-(4,2)
  EXPECT_EQ(below[2], 0.0);
  EXPECT_GE(below[0], 0.0);
  EXPECT_GE(below[1], 0.0);
  EXPECT_NEAR(below[0] + below[1], 1.0, 1e-15);
  const glm::dvec2 foot = below[0] * triangle[0] + below[1] * triangle[1];  // the foot of the perpendicular
  EXPECT_NEAR(glm::dot(foot - glm::dvec2(2.5, 0.0), triangle[1] - triangle[0]), 0.0, 1e-12);
  // A square takes mean value coordinates (5.11).
  const std::vector<glm::dvec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(weightState({0.5, 1.5}, square), meanValueWeights({0.5, 1.5}, square));
  EXPECT_THROW(weightState({0, 0}, std::vector<glm::dvec2>{{0, 0}, {1, 1}, {2, 2}}), Error);
}

}  // namespace
}  // namespace voltra::anim
