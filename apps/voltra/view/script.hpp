// `voltra view --script events.json`: input replayed frame by frame, for tests, demos and
// the viewer's benchmark. The file is {"events": [...]}, each event an object with one
// action (docs/viewer.md lists them); camera moves and edits count as input, so the
// refinement policy sees them as a user's. Read and checked whole before the window opens:
// a bad event is one error naming its index.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "view/camera_controller.hpp"
#include "volume/transfer_function.hpp"

namespace voltra::view {

struct ScriptEvent {
  enum class Kind {
    kOrbit,          // "orbit": [azimuth, elevation] degrees per frame, "frames": N
    kPan,            // "pan": [x, y] view heights per frame, "frames": N
    kZoom,           // "zoom": factor per frame, "frames": N
    kView,           // "view": "+x" ... "-z", or a patient view: "anterior", ... "inferior"
    kReset,          // "reset": true
    kSet,            // "set": {"step": 0.25, "window": [a, b], ...}: scene keys, as --set takes them
    kAddPoint,       // "add_point": [v, r, g, b, a]
    kMovePoint,      // "move_point": [index, v, a]
    kColourPoint,    // "colour_point": [index, r, g, b]
    kDeletePoint,    // "delete_point": index
    kIdle,           // "idle": N frames without input
    kStill,          // "still": true: wait until the refinement has converged
    kScreenshot,     // "screenshot": "file.png" (or .exr, .tiff): the full-quality frame
    kSaveScene,      // "save_scene": "file.json"
    kResize,         // "resize": [width, height]
    kBorder,         // "border": "next" or "previous": t to the next level border (transitions)
    kErrorEstimate,  // "error_estimate": true: the full-quality frame's, into the frames log
    // The trajectories' neighbourhood, as the 2D histogram panel and a ctrl-click set it:
    kHistogramRectangle,  // "histogram_rectangle": [i0, g0, i1, g1], normalized histogram coordinates
    kHistogramDisc,       // "histogram_disc": [i, g, radius]
    kPick,                // "pick": [x, y, diameter]: a sphere where the pixel's ray meets the volume
  };
  Kind kind = Kind::kIdle;
  int frames = 1;
  glm::dvec2 amount{0.0};  // orbit, pan; resize; pick (image pixels, (0, 0) the top-left corner)
  double factor = 1.0;     // zoom; pick (the sphere's diameter, world units)
  int direction = 0;       // border: +1 next, -1 previous
  glm::dvec4 region{0.0};  // histogram_rectangle (min, max); histogram_disc (centre, radius, -)
  AxisView view = AxisView::kPlusZ;
  std::optional<PatientView> patientView;  // view: a patient view rather than an axis view
  nlohmann::json settings;                 // set
  std::size_t index = 0;                   // point edits
  ControlPoint point;                      // add_point; move_point (value, alpha); colour_point (rgb)
  std::filesystem::path path;
  std::size_t source = 0;  // its index in the file, for messages
};

std::vector<ScriptEvent> parseScript(const nlohmann::json& document);
std::vector<ScriptEvent> loadScript(const std::filesystem::path& file);

// The event's action and place, for messages and the frames log ("event 3 (orbit)").
std::string describe(const ScriptEvent& event);

}  // namespace voltra::view
