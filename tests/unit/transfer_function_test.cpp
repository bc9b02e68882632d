// Transfer functions, their baked tables, and the opacity correction against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "volume/opacity.hpp"
#include "volume/transfer_function.hpp"

namespace voltra {
namespace {

TEST(OpacityForLength, MatchesClosedFormAndKeepsDigitsForTinyValues) {
  EXPECT_DOUBLE_EQ(opacityForLength(0.5, 2.0), 0.75);
  EXPECT_DOUBLE_EQ(opacityForLength(0.3, 1.0), 0.3);
  EXPECT_EQ(opacityForLength(1.0, 0.25), 1.0);
  EXPECT_EQ(opacityForLength(0.7, 0.0), 0.0);
  // 1 - (1 - a)^r = r a + r (1 - r) a^2 / 2 + ...: with a = 1e-12 the naive pow form
  // returns 0 or loses every digit; the expm1/log1p form keeps them.
  const double a = 1e-12, r = 0.5;
  EXPECT_NEAR(opacityForLength(a, r) / (r * a), 1.0, 1e-11);
  EXPECT_NEAR(opacityForLength(0.3, 1e-9) / (-1e-9 * std::log1p(-0.3)), 1.0, 1e-8);
  // Opacity just below 1, where (1 - a) keeps only a few digits: (1e-6)^0.5 = 1e-3.
  EXPECT_NEAR(opacityForLength(1.0 - 1e-6, 0.5), 1.0 - 1e-3, 1e-12);
  EXPECT_LE(opacityForLength(1.0 - 1e-15, 4.0), 1.0);
}

TEST(TransferFunction, EvaluatesPiecewiseLinearAndClampsOutside) {
  const TransferFunction tf({{0.2, {0.0, 0.0, 0.0, 0.0}},
                             {0.6, {1.0, 0.5, 0.0, 0.8}},
                             {0.6, {0.0, 1.0, 0.0, 0.1}},
                             {1.0, {0.0, 1.0, 1.0, 0.3}}});
  EXPECT_EQ(tf.evaluate(0.0), glm::dvec4(0.0));
  const glm::dvec4 mid = tf.evaluate(0.4);
  EXPECT_NEAR(mid.r, 0.5, 1e-15);
  EXPECT_NEAR(mid.a, 0.4, 1e-15);
  EXPECT_NEAR(tf.evaluate(0.8).b, 0.5, 1e-15);  // after the jump at 0.6
  EXPECT_NEAR(tf.evaluate(0.8).a, 0.2, 1e-15);
  EXPECT_EQ(tf.evaluate(2.0), glm::dvec4(0.0, 1.0, 1.0, 0.3));
}

TEST(TransferFunction, RejectsBadPointsWithTheirIndex) {
  try {
    TransferFunction({{0.5, {0, 0, 0, 0}}, {0.2, {0, 0, 0, 0}}});
    FAIL() << "decreasing values accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("point 1"), std::string::npos) << error.what();
  }
  EXPECT_THROW(TransferFunction({{0.5, {0, 0, 1.5, 0}}}), Error);
  EXPECT_THROW(TransferFunction({{std::nan(""), {0, 0, 0, 0}}}), Error);
  EXPECT_THROW(TransferFunction(std::vector<ControlPoint>{}), Error);
}

TEST(TransferLut, BakesStepOpacityAndInterpolatesLinearly) {
  const TransferFunction tf({{0.0, {0.0, 0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0, 0.5}}});
  const TransferLut lut = bakeTransferLut(tf, 5, 0.25);
  ASSERT_EQ(lut.rgba.size(), 20u);
  // Entry 2 is at windowed 0.5: alpha 0.25 per voxel, a quarter-voxel step.
  EXPECT_NEAR(lut.rgba[4 * 2 + 3], 1.0 - std::pow(0.75, 0.25), 1e-7);
  EXPECT_NEAR(lut.rgba[4 * 2 + 0], 0.5, 1e-7);
  // Lookup between entries 1 and 2 is their linear blend.
  const glm::dvec4 between = lut.lookup(0.375);
  EXPECT_NEAR(between.r, 0.375, 1e-7);
  EXPECT_NEAR(between.a, 0.5 * (lut.rgba[4 * 1 + 3] + lut.rgba[4 * 2 + 3]), 1e-7);
  // Texture coordinate map puts entry i at the centre of texel i.
  const glm::dvec2 map = lut.textureCoordinateMap();
  EXPECT_NEAR((1.0 * map.x + map.y) * 5 - 0.5, 4.0, 1e-12);
  EXPECT_NEAR((0.0 * map.x + map.y) * 5 - 0.5, 0.0, 1e-12);
}

TEST(TransferLut, MaxOpacityIsExactForTheInterpolatedTable) {
  const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {0.5, {0, 0, 0, 0}}, {0.75, {0, 0, 0, 0.4}}, {1.0, {0, 0, 0, 0}}});
  const TransferLut lut = bakeTransferLut(tf, 9, 1.0);  // entries at multiples of 1/8
  EXPECT_EQ(lut.maxOpacity(0.0, 0.5), 0.0);
  EXPECT_GT(lut.maxOpacity(0.0, 0.51), 0.0);  // entry 0.625 is interpolated into
  EXPECT_NEAR(lut.maxOpacity(0.6, 0.9), 0.4, 1e-7);
  EXPECT_EQ(lut.maxOpacity(1.0, 1.0), 0.0);
}

}  // namespace
}  // namespace voltra
