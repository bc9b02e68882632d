// Parameter transfer functions: monotone with f(0) = 0 and f(1) = 1, the automatic PTF
// giving every voxel 1/N of t under the optimal delay (measured by bisection here), the
// descending PTF as the point reflection, validation of drawn points; easing's fixed points.
#include <random>

#include <gtest/gtest.h>

#include "anim/easing.hpp"
#include "anim/ptf.hpp"
#include "anim/stagger.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

std::vector<uint64_t> someCounts() { return {5, 0, 0, 12, 1, 0, 30, 2}; }

// The smallest t with f(t) >= y, by bisection on the increasing f.
double bisect(const Ptf& f, double y) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) >= y ? hi : lo) = mid;
  }
  return hi;
}

TEST(AnimPtf, AutomaticPtfIsMonotoneFromZeroToOne) {
  for (const double beta : {0.0, 0.1, 1.0}) {
    const Ptf f = Ptf::fromCounts(someCounts(), beta);
    EXPECT_EQ(f(0.0), 0.0);
    EXPECT_EQ(f(1.0), 1.0);
    double previous = -1.0;
    for (int i = 0; i <= 1000; ++i) {
      const double y = f(i / 1000.0);
      if (beta > 0.0)
        EXPECT_GT(y, previous) << beta << " " << i;
      else
        EXPECT_GE(y, previous);
      previous = y;
    }
  }
  // beta = 1: uniform counts give the identity.
  const Ptf uniform = Ptf::fromCounts(someCounts(), 1.0);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(uniform(i / 10.0), i / 10.0, 1e-15);
}

TEST(AnimPtf, WithTheOptimalDelayEveryVoxelGetsOneNthOfT) {
  const std::vector<uint64_t> counts = someCounts();
  const int levels = int(counts.size());
  const double n = 50.0, d = levels - 1;
  const Ptf f = Ptf::fromCounts(counts, 0.0);
  for (int p = 0; p < levels; ++p) {
    // Level p moves while s_p < f(t) < e_p.
    const double s = d * (double(p) / (levels - 1)) / (d + 1), e = (d * (double(p) / (levels - 1)) + 1) / (d + 1);
    const double duration = bisect(f, e) - bisect(f, s);
    EXPECT_NEAR(duration, counts[p] / n, 1e-12) << p;
  }
}

TEST(AnimPtf, DescendingAutomaticPtfIsTheReflectionOfTheAscendingOne) {
  const std::vector<uint64_t> ascending = someCounts();
  const std::vector<uint64_t> descending(ascending.rbegin(), ascending.rend());
  for (const double beta : {0.05, 0.5}) {
    const Ptf up = Ptf::fromCounts(ascending, beta), down = Ptf::fromCounts(descending, beta);
    const Ptf reflected = up.reflected();
    for (int i = 0; i <= 997; ++i) {
      const double t = i / 997.0;
      EXPECT_NEAR(down(t), 1.0 - up(1.0 - t), 1e-12) << t;
      EXPECT_NEAR(reflected(t), 1.0 - up(1.0 - t), 1e-12) << t;
    }
  }
}

TEST(AnimPtf, DrawnPointsAreValidatedAndInterpolated) {
  const Ptf f = Ptf::fromPoints({{0, 0}, {0.5, 0.2}, {1, 1}});
  EXPECT_NEAR(f(0.25), 0.1, 1e-15);
  EXPECT_NEAR(f(0.75), 0.6, 1e-15);
  EXPECT_NEAR(f.inverse(0.6), 0.75, 1e-15);
  EXPECT_FALSE(f.isIdentity());
  EXPECT_TRUE(Ptf::identity().isIdentity());
  const auto message = [](std::vector<glm::dvec2> points) {
    try {
      Ptf::fromPoints(std::move(points));
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{0, 0}, {0.5, 0.5}, {0.5, 0.7}, {1, 1}}).find("points[2]"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {0.5, 0.5}, {0.6, 0.4}, {1, 1}}).find("points[2]"), std::string::npos);
  EXPECT_NE(message({{0, 0.1}, {1, 1}}).find("f(0) = 0"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, 0.9}}).find("f(1) = 1"), std::string::npos);
  EXPECT_NE(message({{0, 0}}).find("at least 2"), std::string::npos);
}

TEST(AnimEasing, FixesZeroHalfOneAndIsMonotone) {
  for (const Easing easing : {Easing::kNone, Easing::kSmoothstep, Easing::kCubic}) {
    EXPECT_EQ(ease(easing, 0.0), 0.0);
    EXPECT_EQ(ease(easing, 0.5), 0.5);
    EXPECT_EQ(ease(easing, 1.0), 1.0);
    double previous = 0.0;
    for (int i = 1; i <= 1000; ++i) {
      const double y = ease(easing, i / 1000.0);
      EXPECT_GT(y, previous);
      previous = y;
    }
  }
  // Smoothstep and cubic start and end at rest: the slope at the ends vanishes.
  for (const Easing easing : {Easing::kSmoothstep, Easing::kCubic}) {
    EXPECT_LT(ease(easing, 1e-6) / 1e-6, 1e-5);
    EXPECT_LT((1.0 - ease(easing, 1.0 - 1e-6)) / 1e-6, 1e-5);
  }
}

}  // namespace
}  // namespace voltra::anim
