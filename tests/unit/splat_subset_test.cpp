// A splat budget's subset (plan/splat_subset.hpp) against brute force: which records it
// draws, the ranges of them a frame's drawn range maps to, its fraction and the opacity each
// drawn splat takes for the voxels it stands for.
#include <cmath>

#include <gtest/gtest.h>

#include "plan/splat_subset.hpp"
#include "reference/hash.hpp"

namespace voltra {
namespace {

TEST(SplatSubset, AListWithinTheBudgetIsDrawnWhole) {
  EXPECT_TRUE(splatSubset(std::nullopt, 1000000).all());
  EXPECT_TRUE(splatSubset(1000, 1000).all());
  EXPECT_TRUE(splatSubset(1000, 0).all());
  EXPECT_FALSE(splatSubset(1000, 1001).all());
}

TEST(SplatSubset, ItsFractionIsTheBudgetsAndEachSplatStandsForItsShare) {
  const SplatSubset quarter = splatSubset(250, 1000);
  EXPECT_EQ(quarter.threshold, 1u << 22);
  EXPECT_DOUBLE_EQ(quarter.exponent, 4.0);
  // The smallest budget of the largest list still draws one hash value of 2^24.
  const SplatSubset tiny = splatSubset(1, 2000000000);
  EXPECT_EQ(tiny.threshold, 1u);
  EXPECT_DOUBLE_EQ(tiny.exponent, 16777216.0);
  // One splat fewer than the list rounds below 2^24: never "all" by rounding.
  EXPECT_LT(splatSubset(99999999, 100000000).threshold, SplatSubset::kAll);
}

TEST(SplatSubset, RecordsAndRangesAreTheBruteForceOnes) {
  std::vector<shader::SplatRecord> records;
  for (uint32_t i = 0; i < 20000; ++i) records.push_back({.voxel = i * 7919u + 13u});
  const SplatSubset subset = splatSubset(5000, records.size());
  const SubsetRecords kept = subsetRecords(records, subset);
  ASSERT_EQ(kept.keptBefore.size(), records.size() + 1);
  std::vector<uint32_t> brute;
  for (uint32_t i = 0; i < records.size(); ++i) {
    if ((reference::pcgHash(records[i].voxel) >> 8u) < subset.threshold) brute.push_back(i);
    EXPECT_EQ(kept.keptBefore[i + 1], brute.size()) << i;
  }
  EXPECT_EQ(kept.indices, brute);
  // A hash: about the budget's count (5000, standard deviation ~61), not a run of indices.
  EXPECT_NEAR(double(brute.size()), 5000.0, 300.0);
  const auto inRange = [&](uint32_t first, uint32_t count) {
    return std::vector<uint32_t>(kept.indices.begin() + kept.keptBefore[first],
                                 kept.indices.begin() + kept.keptBefore[first + count]);
  };
  for (const auto& [first, count] : {std::pair{0u, 20000u}, {0u, 0u}, {137u, 4000u}, {19999u, 1u}, {5000u, 15000u}}) {
    std::vector<uint32_t> expected;
    for (uint32_t i : brute)
      if (i >= first && i < first + count) expected.push_back(i);
    EXPECT_EQ(inRange(first, count), expected) << first << " + " << count;
  }
}

TEST(SplatSubset, ADrawnSplatTakesTheOpacityOfTheVoxelsItStandsFor) {
  const SplatSubset all;
  const SplatSubset quarter = splatSubset(250, 1000);
  for (const double a : {0.0, 1e-7, 0.01, 0.5, 0.999, 1.0}) {
    EXPECT_EQ(subsetOpacity(a, all), a);
    // Four voxels of opacity a one after another.
    double transmittance = 1.0;
    for (int i = 0; i < 4; ++i) transmittance *= 1.0 - a;
    EXPECT_NEAR(subsetOpacity(a, quarter), 1.0 - transmittance, 1e-15) << a;
  }
  EXPECT_EQ(subsetOpacity(1.5, quarter), 1.0);  // out of range: clamped, never above 1
}

}  // namespace
}  // namespace voltra
