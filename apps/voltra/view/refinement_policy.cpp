#include "view/refinement_policy.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace voltra::view {

double predictedMs(const std::vector<RenderLevelTiming>& levels, int level) {
  if (level < 0 || level >= static_cast<int>(levels.size())) return -1.0;
  if (levels[level].ms >= 0.0) return levels[level].ms;
  int nearest = -1;
  for (int i = 0; i < static_cast<int>(levels.size()); ++i) {
    if (levels[i].ms < 0.0 || levels[i].pixels <= 0.0) continue;
    if (nearest < 0 || std::abs(i - level) < std::abs(nearest - level)) nearest = i;
  }
  if (nearest < 0) return -1.0;
  return levels[nearest].ms * levels[level].pixels / levels[nearest].pixels;
}

int levelForBudget(const std::vector<RenderLevelTiming>& levels, double budgetMs) {
  const int coarsest = static_cast<int>(levels.size()) - 1;
  for (int level = 0; level < coarsest; ++level) {
    const double predicted = predictedMs(levels, level);
    if (predicted >= 0.0 && predicted <= budgetMs) return level;
  }
  return coarsest < 0 ? 0 : coarsest;
}

RefinementStep nextStep(const RefinementInputs& inputs, const RefinementPolicy& policy) {
  if (inputs.msSinceInput < policy.stillMs) {
    return {.stage = Stage::kInteractive, .level = levelForBudget(inputs.levels, policy.budgetMs)};
  }
  if (!inputs.fullFrameCurrent) return {.stage = Stage::kFull, .level = 0};
  if (inputs.jitter && inputs.accumulated < policy.maxAccumulated) return {.stage = Stage::kAccumulate, .level = 0};
  return {.stage = Stage::kIdle, .level = 0};
}

double smoothedMs(double previous, double measured, double smoothing) {
  if (previous < 0.0) return measured;
  return previous + smoothing * (measured - previous);
}

std::string_view stageName(Stage stage) {
  switch (stage) {
    case Stage::kInteractive: return "interactive";
    case Stage::kFull: return "full";
    case Stage::kAccumulate: return "refining";
    case Stage::kIdle: return "converged";
  }
  return "?";
}

std::optional<int> levelSplatBudget(std::optional<int> sceneBudget, glm::ivec2 pixels, int divisor) {
  if (divisor == 1) return sceneBudget;
  const double perPixel = double(kInteractiveSplatsPerPixel) * pixels.x * pixels.y;
  const int budget = int(std::min(perPixel, double(std::numeric_limits<int>::max())));
  return sceneBudget ? std::min(*sceneBudget, budget) : budget;
}

}  // namespace voltra::view
