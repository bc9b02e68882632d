// The Pareto front: non-dominated (time, error) points, by increasing time.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "study/pareto.hpp"

namespace voltra::app {
namespace {

using Indices = std::vector<std::size_t>;

TEST(ParetoFront, KeepsThePointsNothingBeatsInBoth) {
  const std::vector<Cost> points = {
      {10.0, 1e-2},  // 0: front
      {20.0, 2e-2},  // 1: dominated by 0
      {30.0, 1e-3},  // 2: front
      {5.0, 5e-2},   // 3: front (fastest)
      {40.0, 1e-3},  // 4: as accurate as 2 but slower
      {50.0, 5e-4},  // 5: front (most accurate)
  };
  EXPECT_EQ(paretoFront(points), (Indices{3, 0, 2, 5}));
}

TEST(ParetoFront, TiesKeepTheFirstAndEqualTimesTheMoreAccurate) {
  const std::vector<Cost> points = {{10.0, 1e-2}, {10.0, 1e-2}, {10.0, 1e-3}, {20.0, 1e-3}};
  EXPECT_EQ(paretoFront(points), (Indices{2}));
  const std::vector<Cost> same = {{1.0, 1.0}, {1.0, 1.0}};
  EXPECT_EQ(paretoFront(same), (Indices{0}));
}

TEST(ParetoFront, IgnoresNonFinitePointsAndEmptyInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Cost> points = {{nan, 0.0}, {1.0, nan}, {2.0, 1.0}, {inf, 0.0}, {3.0, 0.5}};
  EXPECT_EQ(paretoFront(points), (Indices{2, 4}));
  EXPECT_TRUE(paretoFront({}).empty());
}

TEST(ParetoFront, MatchesBruteForce) {
  // A deterministic cloud: every point is on the front exactly when no other is
  // at least as good in both and better in one.
  std::vector<Cost> points;
  for (int i = 0; i < 60; ++i) points.push_back({double((i * 37) % 23 + 1), double((i * 53) % 19 + 1)});
  std::vector<bool> expected(points.size(), true);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = 0; j < points.size(); ++j) {
      const bool noWorse = points[j].time <= points[i].time && points[j].error <= points[i].error;
      const bool better = points[j].time < points[i].time || points[j].error < points[i].error;
      if (j != i && noWorse && (better || j < i)) expected[i] = false;
    }
  }
  std::vector<bool> actual(points.size(), false);
  for (std::size_t i : paretoFront(points)) actual[i] = true;
  EXPECT_EQ(actual, expected);
}

}  // namespace
}  // namespace voltra::app
