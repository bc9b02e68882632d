// What the viewer renders next, as a pure function of the frame times measured so far and
// the time since the last input: while the user moves, the finest resolution level whose
// predicted time fits the budget (then upscaled); once still, the full resolution at the
// scene's jitter seed (the full-quality frame that screenshots and saved scenes match); then,
// where the scene jitters, more jittered frames averaged in until the image converges.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::view {

struct RefinementPolicy {
  double budgetMs = 80.0;   // render time per interactive frame (leaves ~20 ms of 100 for the rest)
  double stillMs = 150.0;   // no input for this long: the user is still
  int maxAccumulated = 16;  // jittered frames averaged (the first at the scene's seed)
  double smoothing = 0.5;   // weight of a new measurement in a level's running time
};

struct RenderLevelTiming {
  double pixels = 0.0;  // of the level's image
  double ms = -1.0;     // running render time; negative: not measured yet
};

struct RefinementInputs {
  double msSinceInput = 0.0;
  bool fullFrameCurrent = false;  // the full-quality frame of the current settings and camera is shown
  int accumulated = 0;            // frames in the shown average (1: the full-quality frame alone)
  bool jitter = false;
  std::vector<RenderLevelTiming> levels;  // level 0 is full resolution, then coarser
};

enum class Stage { kInteractive, kFull, kAccumulate, kIdle };

struct RefinementStep {
  Stage stage = Stage::kIdle;
  int level = 0;  // which resolution to render (kInteractive); 0 otherwise
};

// Predicted render time of `level`: its own running time, else that of the nearest measured
// level scaled by pixel count (ray casting costs per ray); negative when none is measured.
double predictedMs(const std::vector<RenderLevelTiming>& levels, int level);

// The finest level predicted to fit `budgetMs`; the coarsest where none does or where
// nothing is measured yet (the first interactive frames then measure the cheap end).
int levelForBudget(const std::vector<RenderLevelTiming>& levels, double budgetMs);

RefinementStep nextStep(const RefinementInputs& inputs, const RefinementPolicy& policy);

// A level's running time after a new measurement.
double smoothedMs(double previous, double measured, double smoothing);

std::string_view stageName(Stage stage);

// Splats a coarser level draws at most per pixel of its image (splats.budget): its frames
// are shown only while the user moves, and on a CPU a frame's splats cost per point.
inline constexpr int kInteractiveSplatsPerPixel = 4;

// The splat budget of a level of `pixels` (`divisor` 1: the full level, the scene's own).
std::optional<int> levelSplatBudget(std::optional<int> sceneBudget, glm::ivec2 pixels, int divisor);

}  // namespace voltra::view
