// The transitions panel's edits of a drawn PTF (view/ptf_edits.hpp): whatever the sequence
// of inserts, moves (to anywhere, outside [0, 1]^2 too) and removals, the points stay a PTF
// that anim::Ptf::fromPoints accepts, with their ends at (0, 0) and (1, 1).
#include <random>

#include <gtest/gtest.h>

#include "anim/ptf.hpp"
#include "view/ptf_edits.hpp"

namespace voltra::view {
namespace {

TEST(ViewPtfEdits, EverySequenceOfEditsKeepsAValidPtf) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> anywhere(-0.5, 1.5);
  std::vector<glm::dvec2> points = ptfPointsOrIdentity({});
  ASSERT_EQ(points, (std::vector<glm::dvec2>{{0, 0}, {1, 1}}));
  for (int edit = 0; edit < 2000; ++edit) {
    const int what = int(random() % 3);
    const std::size_t index = random() % points.size();
    if (what == 0 && points.size() < 12) points = insertPtfPoint(points);
    if (what == 1) points = movePtfPoint(points, index, {anywhere(random), anywhere(random)});
    if (what == 2) points = removePtfPoint(points, index);
    ASSERT_GE(points.size(), 2u);
    ASSERT_EQ(points.front(), glm::dvec2(0.0)) << edit;
    ASSERT_EQ(points.back(), glm::dvec2(1.0)) << edit;
    ASSERT_NO_THROW(anim::Ptf::fromPoints(points)) << edit;
  }
}

TEST(ViewPtfEdits, InsertsInTheWidestGapAndClampsMovesInsideTheNeighbours) {
  std::vector<glm::dvec2> points = {{0, 0}, {0.2, 0.5}, {1, 1}};
  points = insertPtfPoint(points);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[2], glm::dvec2(0.6, 0.75));  // the gap from t = 0.2 to 1
  const std::vector<glm::dvec2> moved = movePtfPoint(points, 1, {0.9, -1.0});
  EXPECT_LT(moved[1].x, points[2].x);
  EXPECT_GT(moved[1].y, 0.0);
  EXPECT_EQ(movePtfPoint(points, 0, {0.5, 0.5}), points);  // the ends stay
  EXPECT_EQ(removePtfPoint(points, 3), points);
  EXPECT_EQ(removePtfPoint(points, 1).size(), 3u);
}

}  // namespace
}  // namespace voltra::view
