// The exact transfer function (volume/transfer_ramps.hpp) against the control points it
// comes from, its opacity correction against opacityForLength, and the skipping bound that
// keeps the table a safe guide for what the exact function gives opacity.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "volume/opacity.hpp"
#include "volume/transfer_ramps.hpp"

namespace voltra {
namespace {

// The bench workload's function (../shared/bench/workload.md), its colour a ramp given to
// six digits at each point.
TransferFunction benchFunction() {
  return TransferFunction({{0.0, {0.2, 0.4, 1.0, 0.0}},
                           {0.078431, {0.2, 0.4, 1.0, 0.0}},
                           {0.235294, {0.33617, 0.468085, 0.880851, 0.004}},
                           {0.470588, {0.540426, 0.570213, 0.702128, 0.04}},
                           {0.784314, {0.812766, 0.706383, 0.46383, 0.3}},
                           {1.0, {1.0, 0.8, 0.3, 0.6}}});
}

// Opaque only in a band, with a jump (two points at 0.55) and a colour kink.
TransferFunction bandWithJump() {
  return TransferFunction({{0.3, {1.0, 0.5, 0.2, 0.0}},
                           {0.4, {1.0, 0.5, 0.2, 0.2}},
                           {0.55, {0.2, 0.9, 0.6, 0.7}},
                           {0.55, {0.9, 0.1, 0.1, 0.1}},
                           {0.7, {0.3, 0.5, 1.0, 0.0}}});
}

void expectMatchesPoints(const TransferFunction& function, double colorTolerance) {
  const TransferRamps ramps = makeTransferRamps(function, -1);
  for (int i = 0; i <= 20000; ++i) {
    const double w = i / 20000.0;
    const glm::dvec4 expected = function.evaluate(w);
    const glm::dvec4 got = ramps.evaluate(w);
    ASSERT_NEAR(got.a, expected.a, 1e-12) << "w " << w;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(got[c], expected[c], colorTolerance) << "w " << w << " channel " << c;
  }
}

TEST(TransferRamps, EvaluateTheControlPointsFunction) {
  expectMatchesPoints(benchFunction(), kColorMergeTolerance);
  expectMatchesPoints(bandWithJump(), 1e-12);
  expectMatchesPoints(TransferFunction::ramp(), 1e-12);
  expectMatchesPoints(TransferFunction({{0.4, {0.1, 0.2, 0.3, 0.4}}}), 1e-12);
}

TEST(TransferRamps, JumpsAreRightContinuousLikeThePoints) {
  const TransferRamps ramps = makeTransferRamps(bandWithJump(), 0);
  EXPECT_NEAR(ramps.evaluate(0.55).a, 0.1, 1e-12);
  EXPECT_NEAR(ramps.evaluate(0.55).r, 0.9, 1e-12);
  // A jump rises over 2^-40, far below a float ulp of the shader's windowed values.
  EXPECT_NEAR(ramps.evaluate(0.55 - 1e-9).a, 0.7, 1e-6);
  EXPECT_NEAR(ramps.evaluate(0.55 - 1e-9).r, 0.2, 1e-6);
}

TEST(TransferRamps, ListsOnlyThePiecesThatChangeAChannel) {
  const TransferRamps bench = makeTransferRamps(benchFunction(), -1);
  EXPECT_EQ(bench.alpha.size(), 4u) << "the constant first piece costs nothing";
  EXPECT_EQ(bench.color.size(), 1u) << "a ramp through four points is one colour ramp";
  // A kink far above the merge tolerance stays a kink.
  const TransferRamps kinked = makeTransferRamps(
      TransferFunction({{0.0, {0.0, 0.0, 0.0, 0.5}}, {0.5, {0.5 + 1e-3, 0.5, 0.5, 0.5}}, {1.0, {1.0, 1.0, 1.0, 0.5}}}),
      0);
  EXPECT_EQ(kinked.color.size(), 2u);
  EXPECT_EQ(kinked.alpha.size(), 0u);
}

TEST(TransferRamps, ClassifyCorrectsOpacityForTheStep) {
  const TransferFunction function = bandWithJump();
  for (int exponent : {-3, -1, 0, 2}) {
    const TransferRamps ramps = makeTransferRamps(function, exponent);
    for (double w : {0.35, 0.45, 0.6}) {
      const double alpha = function.evaluate(w).a;
      EXPECT_NEAR(ramps.classify(w).a, 1.0 - std::pow(1.0 - alpha, std::ldexp(1.0, exponent)), 1e-12);
    }
  }
}

TEST(OpacityForPowerOfTwo, MatchesOpacityForLengthWithoutCancellation) {
  for (int exponent = kMinStepExponent; exponent <= kMaxStepExponent; ++exponent) {
    for (double alpha : {0.0, 1e-30, 1e-12, 1e-6, 0.01, 0.5, 0.99, 1.0 - 1e-9, 1.0}) {
      const double expected = opacityForLength(alpha, std::ldexp(1.0, exponent));
      EXPECT_NEAR(opacityForPowerOfTwo(alpha, exponent), expected, 1e-13 * expected)
          << "alpha " << alpha << " exponent " << exponent;
    }
  }
}

TEST(ExactTransferRamps, NeedAPowerOfTwoStepAndFewPieces) {
  EXPECT_EQ(powerOfTwoExponent(0.5), -1);
  EXPECT_EQ(powerOfTwoExponent(1.0), 0);
  EXPECT_EQ(powerOfTwoExponent(64.0), 6);
  EXPECT_EQ(powerOfTwoExponent(0.3), std::nullopt);
  EXPECT_EQ(powerOfTwoExponent(std::ldexp(1.0, -7)), std::nullopt);
  EXPECT_EQ(powerOfTwoExponent(0.0), std::nullopt);
  std::string why;
  EXPECT_TRUE(exactTransferRamps(benchFunction(), 0.25, &why));
  EXPECT_FALSE(exactTransferRamps(benchFunction(), 0.3, &why));
  EXPECT_NE(why.find("power of two"), std::string::npos) << why;
  std::vector<ControlPoint> saw;
  for (int i = 0; i <= 9; ++i) saw.push_back({i / 9.0, {0.5, 0.5, 0.5, i % 2 ? 0.8 : 0.1}});
  EXPECT_FALSE(exactTransferRamps(TransferFunction(saw), 0.5, &why));
  EXPECT_NE(why.find("9 pieces"), std::string::npos) << why;
  saw.pop_back();
  EXPECT_TRUE(exactTransferRamps(TransferFunction(saw), 0.5, &why)) << "8 pieces fit";
  EXPECT_EQ(rampCapacity(0), 0);
  EXPECT_EQ(rampCapacity(3), 4);
  EXPECT_EQ(rampCapacity(8), 8);
}

// The table a skipping plan reads must bound the exact function: entry i bounds f(i/M) and
// one of each interval's two entries bounds f inside it.
TEST(BoundOpacityForSkipping, TableBoundsTheExactFunction) {
  // A spike between two table entries: the plain table never sees it.
  const double spacing = 1.0 / 4095.0;
  const double centre = 2000.5 * spacing;
  const TransferFunction spike({{centre - 0.3 * spacing, {1.0, 1.0, 1.0, 0.0}},
                                {centre, {1.0, 1.0, 1.0, 0.9}},
                                {centre + 0.3 * spacing, {1.0, 1.0, 1.0, 0.0}}});
  TransferLut lut = bakeTransferLut(spike, 4096, 0.5);
  EXPECT_EQ(lut.maxOpacity(centre, centre), 0.0) << "the plain table misses the spike";
  boundOpacityForSkipping(lut, spike);
  EXPECT_GE(lut.maxOpacity(centre, centre), static_cast<float>(opacityForLength(0.9, 0.5)));

  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const TransferFunction& function : {spike, bandWithJump(), benchFunction()}) {
    TransferLut bounded = bakeTransferLut(function, 4096, 0.5);
    boundOpacityForSkipping(bounded, function);
    for (int i = 0; i < 20000; ++i) {
      double lo = uniform(random), hi = lo + 0.01 * uniform(random) * uniform(random);
      if (i % 2) lo = hi = centre + (uniform(random) - 0.5) * 2.0 * spacing;  // around the spike, points
      const double exact = opacityForLength(function.maxAlpha(lo, hi), 0.5);
      ASSERT_GE(bounded.maxOpacity(lo, hi), static_cast<float>(exact)) << "[" << lo << ", " << hi << "]";
    }
  }
}

TEST(BoundOpacityForSkipping, KeepsTransparentValuesTransparent) {
  // Opacity rising from 0 at the background value: the background's bricks stay skipped.
  const TransferFunction ramp = TransferFunction::ramp();
  TransferLut lut = bakeTransferLut(ramp, 4096, 0.5);
  boundOpacityForSkipping(lut, ramp);
  EXPECT_EQ(lut.maxOpacity(0.0, 0.0), 0.0);
  EXPECT_GT(lut.maxOpacity(0.0, 1e-5), 0.0);
  // Transparent below 0.3 and above 0.7: both stay transparent.
  const TransferFunction band = bandWithJump();
  TransferLut bounded = bakeTransferLut(band, 4096, 0.5);
  boundOpacityForSkipping(bounded, band);
  EXPECT_EQ(bounded.maxOpacity(0.0, 1228.0 / 4095.0), 0.0);  // the last entry below 0.3
  EXPECT_EQ(bounded.maxOpacity(2867.0 / 4095.0, 1.0), 0.0);  // the first entry above 0.7
}

}  // namespace
}  // namespace voltra
