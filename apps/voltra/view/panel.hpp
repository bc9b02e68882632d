// The viewer's panels (Dear ImGui windows). Each draws from and edits a PanelContext: the
// settings being edited and what the last frame measured. A panel only edits the settings
// and raises requests; the viewer's loop decides how an edit reaches the renderers
// (render_levels.hpp). A new panel is one more Panel.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anim/transition.hpp"
#include "render/frame.hpp"
#include "scene/scene.hpp"
#include "view/camera_controller.hpp"
#include "view/refinement_policy.hpp"
#include "view/value_bins.hpp"

namespace voltra::view {

// What the status line shows: the frame on screen and how it was made.
struct ViewStatus {
  Stage stage = Stage::kIdle;
  glm::ivec2 size{0};      // of the frame shown (before upscaling)
  glm::ivec2 fullSize{0};  // the full-quality image
  int accumulated = 0;
  double renderMs = 0.0;  // wall time of the last render, read-back included
  double loopMs = 0.0;    // last frame to frame
  double buildMs = 0.0;   // the last renderer built (an edit without change path, a new level)
  std::vector<render::PassTime> passes;
  uint64_t samples = 0;
  std::size_t splats = 0;  // drawn: voxels on the move or in a histogram, or a splat scene's
  std::size_t lines = 0;   // segments drawn: the scene's lines and a transition's trajectories
  std::string message;     // the last refused edit, or the last file written
  std::string estimate;    // the error estimate of the full-quality frame shown; empty: none asked, or stale
};

struct PanelRequests {
  bool resetCamera = false;
  std::optional<AxisView> view;
  std::optional<PatientView> patientView;
  bool screenshot = false;
  bool saveScene = false;
  bool errorEstimate = false;
};

struct PanelContext {
  Scene& settings;  // edited in place; `edited` says it changed this frame
  const ValueBins& bins;
  const ViewStatus& status;
  std::string& screenshotPath;
  std::string& scenePath;
  double& pickDiameter;  // world units: the sphere a ctrl-click on the volume selects
  // The transition's settings as the renderers built them (scenes with `animation`), read
  // only: the level borders the transition panel jumps to. Null until a renderer exists.
  const anim::TransitionSettings* transition = nullptr;
  float uiScale = 1.0f;  // fixed sizes in screen units are multiplied by it (HiDPI)
  bool edited = false;
  PanelRequests requests;
};

class Panel {
 public:
  virtual ~Panel() = default;
  virtual void draw(PanelContext& context) = 0;
};

std::unique_ptr<Panel> makeRenderingPanel();
std::unique_ptr<Panel> makeTransferPanel();
std::unique_ptr<Panel> makeStatusPanel();
// Scenes with `animation`: t = k / 2^24 (a slider, steps of 1, 2^8 and 2^16, play).
std::unique_ptr<Panel> makeTransitionPanel();
// The 2D histogram of `volume`'s animated voxels; with `animation`, the trajectories'
// neighbourhood dragged on it and its bins highlighted.
std::unique_ptr<Panel> makeHistogramPanel(const Volume& volume);

}  // namespace voltra::view
