// The per-frame state against per-voxel brute force written here: the splat records drawn
// are exactly the voxels whose t_a > 0 (forward) or < 1 (reverse), for a sweep of k with
// every border, ascending and descending; the raycaster keeps the complement; the t_a
// table reaches (5.16)'s resolution; the thresholds lie between attained values.
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "anim/stagger.hpp"
#include "anim/transition.hpp"
#include "core/error.hpp"

namespace voltra::anim {
namespace {

__extension__ using Wide = __int128;

// A level table of random counts (some empty inside), voxels in index order.
LevelTable randomLevels(int levels, unsigned seed) {
  std::mt19937 random(seed);
  LevelTable table;
  table.attribute = DelayAttribute::kIntensity;
  table.binCount = levels;
  table.counts.assign(std::size_t(levels), 0);
  table.valueRanges.assign(std::size_t(levels), ValueRange{1e300, -1e300});
  for (int v = 0; v < 40 * levels; ++v) {
    int q = int(random() % levels);
    if (q % 5 == 2) continue;  // empty levels
    table.levelOfVoxel.push_back(uint32_t(q));
    ++table.counts[q];
    const double value = (q + 0.1 + 0.8 * (random() % 1000) / 1000.0) / levels;
    table.valueRanges[q].min = std::min(table.valueRanges[q].min, value);
    table.valueRanges[q].max = std::max(table.valueRanges[q].max, value);
  }
  return table;
}

TEST(AnimTransition, DrawnSplatsAreTheVoxelsThatMovedForEveryBorder) {
  const int levels = 16;
  const LevelTable table = randomLevels(levels, 4);
  for (const bool reverse : {false, true}) {
    for (const DelayOrder order : {DelayOrder::kAscending, DelayOrder::kDescending}) {
      AnimationSettings settings;
      settings.delay.order = order;
      settings.delay.value.reset();  // optimal: 15
      if (reverse) {
        settings.from = Representation::kHistogram2d;
        settings.to = Representation::kVolume;
      }
      const TransitionSettings transition = resolveTransition(settings, table);
      ASSERT_EQ(transition.delay, 15.0);
      const std::vector<uint64_t> offsets = splatLevelOffsets(transition, table);
      const std::vector<uint32_t> list = splatOrder(transition, table);
      std::vector<uint32_t> ks = {0, 1, (1u << 24) - 1, 1u << 24};
      for (uint32_t p = 0; p <= 16; ++p) {
        for (const int delta : {-1, 0, 1}) {
          const int64_t k = int64_t(p) * (1 << 20) + delta;  // borders p / 16
          if (k >= 0 && k <= (1 << 24)) ks.push_back(uint32_t(k));
        }
      }
      for (const uint32_t k : ks) {
        const TransitionState state = transitionState(transition, offsets, k);
        std::set<uint32_t> drawn, atDestination;
        for (uint64_t r = state.splats.first; r < state.splats.first + state.splats.count; ++r) drawn.insert(list[r]);
        ASSERT_LE(state.splatsAtDestination, state.splats.count) << k;
        for (uint64_t r = 0; r < state.splatsAtDestination; ++r) atDestination.insert(list[state.splats.first + r]);
        std::set<uint32_t> expected, expectedAtDestination;
        for (uint32_t v = 0; v < table.levelOfVoxel.size(); ++v) {
          const int q = int(table.levelOfVoxel[v]);
          const int p = order == DelayOrder::kAscending ? q : levels - 1 - q;
          // t_a > 0 iff k (d + 1)(Q - 1) > d p 2^24; t_a = 1 iff it is >= (d p + Q - 1) 2^24.
          const Wide scaled = Wide(k) * 16 * 15, border = Wide(15) * p * (1 << 24);
          const bool departed = scaled > border, arrived = scaled >= border + Wide(15) * (1 << 24);
          const bool inGrid = reverse ? arrived : !departed;
          if (!inGrid) expected.insert(v);
          // Reverse, the arrived are back in the grid: none drawn sits at its destination.
          if (!reverse && arrived) expectedAtDestination.insert(v);
          const bool kept = uint32_t(q) >= state.raycastFirstLevel && uint32_t(q) < state.raycastEndLevel;
          EXPECT_EQ(kept, inGrid) << "k " << k << " voxel " << v;
        }
        EXPECT_EQ(drawn, expected) << "k " << k << (reverse ? " reverse" : "") << " order " << nameOf(order);
        EXPECT_EQ(atDestination, expectedAtDestination) << "k " << k << (reverse ? " reverse" : "");
      }
    }
  }
}

TEST(AnimTransition, SplatListIsSortedByDeparturePositionThenIndex) {
  const LevelTable table = randomLevels(9, 8);
  AnimationSettings settings;
  settings.delay.order = DelayOrder::kDescending;
  const TransitionSettings transition = resolveTransition(settings, table);
  const std::vector<uint32_t> list = splatOrder(transition, table);
  ASSERT_EQ(list.size(), table.levelOfVoxel.size());
  for (std::size_t r = 1; r < list.size(); ++r) {
    const int before = 8 - int(table.levelOfVoxel[list[r - 1]]), after = 8 - int(table.levelOfVoxel[list[r]]);
    EXPECT_TRUE(before < after || (before == after && list[r - 1] < list[r])) << r;
  }
}

TEST(AnimTransition, TaTableReachesTheStepsOfEquation516) {
  // 4096 levels (the default cap on intensity bins), d = 4095: 4097 distinct t_a per level.
  LevelTable table;
  table.counts.assign(4096, 1);
  table.valueRanges.assign(4096, ValueRange{0, 0});
  for (uint32_t q = 0; q < 4096; ++q) table.levelOfVoxel.push_back(q);
  AnimationSettings settings;
  settings.delay.value.reset();
  const TransitionSettings transition = resolveTransition(settings, table);
  const std::vector<uint64_t> offsets = splatLevelOffsets(transition, table);
  const int position = 1234;
  std::set<double> values;
  for (uint32_t k = position * 4096u; k <= (position + 1) * 4096u; ++k) {
    const TransitionState state = transitionState(transition, offsets, k);
    double ta = 0.0;  // not departed yet at its start border
    for (const MovingLevel& m : state.moving) {
      if (m.position == uint32_t(position)) ta = m.ta;
    }
    if (k == (position + 1) * 4096u) ta = 1.0;  // arrived at its end border
    values.insert(ta);
    EXPECT_NEAR(ta, double(k - position * 4096u) / 4096.0, 1e-12);
  }
  EXPECT_EQ(values.size(), stepsOfLevel(4095, 4096, position));
  EXPECT_EQ(values.size(), 4097u);
}

TEST(AnimTransition, PtfAndEasingGoThroughTheDoublePath) {
  const LevelTable table = randomLevels(10, 12);
  AnimationSettings settings;
  settings.ptf = PtfKind::kCdf;
  settings.easing = Easing::kSmoothstep;
  settings.delay.value = 9.0;
  const TransitionSettings transition = resolveTransition(settings, table);
  EXPECT_FALSE(transition.exact());
  const std::vector<uint64_t> offsets = splatLevelOffsets(transition, table);
  for (uint32_t k = 0; k <= (1u << 24); k += 99991) {
    const TransitionState state = transitionState(transition, offsets, k);
    EXPECT_EQ(state.tPrime, transition.ptf(state.t));
    const MovedLevels expected = movedLevels(state.tPrime, 9.0, 10);
    EXPECT_EQ(state.departed, expected.departed);
    EXPECT_EQ(state.arrived, expected.arrived);
    for (const MovingLevel& m : state.moving) {
      const double raw = std::clamp(state.tPrime * 10.0 - 9.0 * m.position / 9.0, 0.0, 1.0);
      EXPECT_NEAR(m.ta, raw * raw * (3 - 2 * raw), 1e-12);
    }
  }
}

TEST(AnimTransition, KeptValueBoundsLieMidwayBetweenAttainedValues) {
  const LevelTable table = randomLevels(10, 2);  // levels 2 and 7 are empty
  const ValueRange bounds = keptValueBounds(table, 3, 7);
  EXPECT_EQ(bounds.min, 0.5 * (table.valueRanges[1].max + table.valueRanges[3].min));
  EXPECT_EQ(bounds.max, 0.5 * (table.valueRanges[6].max + table.valueRanges[8].min));
  EXPECT_EQ(keptValueBounds(table, 0, 10).min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(keptValueBounds(table, 0, 10).max, std::numeric_limits<double>::infinity());
}

TEST(AnimTransition, NothingAnimatedIsAnErrorNamingTheAttribute) {
  LevelTable empty;
  empty.attribute = DelayAttribute::kGradient;
  try {
    resolveTransition(AnimationSettings{}, empty);
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("\"gradient\""), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace voltra::anim
