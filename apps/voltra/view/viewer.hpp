// The viewer's loop: input and scripted events move the camera and edit the settings, the
// refinement policy picks what to render, the frame (or the running mean of jittered ones)
// goes to the window with the panels over it, and every frame's times are kept for the
// frames log.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/context.hpp"
#include "view/display_pixels.hpp"
#include "view/panel.hpp"
#include "view/presenter.hpp"
#include "view/refinement_policy.hpp"
#include "view/render_levels.hpp"
#include "view/script.hpp"
#include "view/ui_context.hpp"
#include "view/value_bins.hpp"
#include "view/window.hpp"

namespace voltra::view {

struct ViewerOptions {
  double budgetMs = 80.0;
  std::vector<ScriptEvent> script;  // empty: interactive; else replayed, then the window closes
  std::optional<std::filesystem::path> framesLog;
  std::optional<double> uiScale;  // --ui-scale; else the monitor's (ui_scale.hpp)
};

class Viewer {
 public:
  // `scene`: defaults and early termination resolved; its image is the window's size.
  Viewer(gpu::Context& context, Window& window, const Volume& volume, Scene scene, ViewerOptions options);
  ~Viewer();

  // Until the window closes (or the script ends). Scripted errors throw.
  void run();

 private:
  void frame();
  bool stepScript();  // true where the event moved the camera or edited the settings
  bool applyPending();
  void followWindowSize();
  void renderStep();
  void ensureFullFrame();
  void writeScreenshot(const std::filesystem::path& path);
  void saveScene(const std::filesystem::path& path);
  void estimateError();
  Scene withSettings(const nlohmann::json& keys) const;
  void writeFramesLog() const;
  // trajectories.select becomes a sphere of `diameter` about the first voxel the ray of
  // `pixel` (full image) meets with opacity above kPickOpacity; false where it meets none.
  bool pickNeighbourhood(glm::dvec2 pixel, double diameter);
  double nowMs() const;

  gpu::Context& context_;
  Window& window_;
  const Volume& volume_;
  ViewerOptions options_;
  RefinementPolicy policy_;
  UiContext ui_;
  Presenter presenter_;
  RenderLevels levels_;
  ValueBins bins_;
  std::vector<std::unique_ptr<Panel>> panels_;

  CameraSettings home_;
  CameraSettings camera_;
  Scene edited_;                             // what the panels show and edit
  std::optional<Scene> pending_;             // an edit not yet given to the renderers
  std::optional<ScriptEvent> pendingEvent_;  // the scripted event that made it
  std::vector<RenderLevelTiming> timings_;

  double lastInputMs_ = -1e9;
  bool fullCurrent_ = false;
  int accumulated_ = 0;
  render::Frame fullFrame_;
  std::vector<float> mean_;
  DisplayPixels shown_;
  ViewStatus status_;
  Stage lastStage_ = Stage::kIdle;
  std::string screenshotPath_ = "voltra-view.png";
  std::string scenePath_ = "voltra-view.json";
  double pickDiameter_ = 1.0;  // world units; a tenth of the volume's diagonal at the start

  glm::ivec2 lastFramebuffer_{0};
  double framebufferChangedMs_ = 0.0;

  std::size_t event_ = 0;
  int eventFrame_ = 0;
  double lastInputOfStillMs_ = 0.0;
  std::vector<double> stillMs_;  // per "still": from the last input to the full-quality frame
  int rebuilds_ = 0;             // edits without a change path: the renderers built again

  std::chrono::steady_clock::time_point start_;
  double lastLoopMs_ = 0.0;
  int frameIndex_ = 0;
  nlohmann::json log_ = nlohmann::json::array();
  nlohmann::json estimates_ = nlohmann::json::array();  // the frames log's error_estimates
};

}  // namespace voltra::view
