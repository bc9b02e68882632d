#include "view/script.hpp"

#include <cmath>
#include <fstream>

#include "core/error.hpp"

namespace voltra::view {
namespace {

using nlohmann::json;

// In the order of ScriptEvent::Kind.
constexpr const char* kActions[] = {
    "orbit",          "pan",        "zoom",         "view",         "reset",          "set",
    "add_point",      "move_point", "colour_point", "delete_point", "idle",           "still",
    "screenshot",     "save_scene", "resize",       "border",       "error_estimate", "histogram_rectangle",
    "histogram_disc", "pick"};

double number(const json& value, const std::string& where) {
  if (!value.is_number()) fail(where, ": expected a number, got ", value.dump());
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(where, ": not finite");
  return v;
}

std::vector<double> numbers(const json& value, std::size_t count, const std::string& where) {
  if (!value.is_array() || value.size() != count) fail(where, ": expected ", count, " numbers, got ", value.dump());
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(number(value[i], where));
  return out;
}

std::size_t pointIndex(double value, const std::string& where) {
  if (value < 0.0 || value != std::floor(value)) fail(where, ": a point index is a whole number from 0, got ", value);
  return static_cast<std::size_t>(value);
}

ScriptEvent parseEvent(const json& item, std::size_t index) {
  const std::string where = concat("event ", index);
  if (!item.is_object()) fail(where, ": expected an object, got ", item.dump());
  ScriptEvent e;
  e.source = index;
  std::string action;
  for (const auto& [key, value] : item.items()) {
    if (key == "frames") continue;
    bool known = false;
    for (const char* name : kActions) known |= key == name;
    if (!known) fail(where, ": unknown action '", key, "' (docs/viewer.md lists the actions)");
    if (!action.empty()) fail(where, ": two actions ('", action, "' and '", key, "'); one per event");
    action = key;
  }
  if (action.empty()) fail(where, ": no action");
  const json& v = item.at(action);
  const std::string at = where + " (" + action + ")";
  if (item.contains("frames")) {
    const double frames = number(item["frames"], at + ".frames");
    if (frames < 1 || frames > 1e6 || frames != std::floor(frames))
      fail(at, ".frames: a whole number from 1 to 1e6, got ", frames);
    if (action != "orbit" && action != "pan" && action != "zoom") fail(at, ": only orbit, pan and zoom take frames");
    e.frames = static_cast<int>(frames);
  }
  if (action == "orbit" || action == "pan") {
    e.kind = action == "orbit" ? ScriptEvent::Kind::kOrbit : ScriptEvent::Kind::kPan;
    const auto a = numbers(v, 2, at);
    e.amount = {a[0], a[1]};
  } else if (action == "zoom") {
    e.kind = ScriptEvent::Kind::kZoom;
    e.factor = number(v, at);
    if (!(e.factor > 0.0)) fail(at, ": the factor must be positive, got ", e.factor);
  } else if (action == "view") {
    e.kind = ScriptEvent::Kind::kView;
    const std::string name = v.is_string() ? v.get<std::string>() : std::string();
    const auto view = parseAxisView(name);
    e.patientView = parsePatientView(name);
    if (!view && !e.patientView)
      fail(at,
           ": expected one of \"+x\", \"-x\", \"+y\", \"-y\", \"+z\", \"-z\", \"anterior\", \"posterior\", "
           "\"left\", \"right\", \"superior\", \"inferior\", got ",
           v.dump());
    if (view) e.view = *view;
  } else if (action == "reset" || action == "still" || action == "error_estimate") {
    if (v != json(true)) fail(at, ": expected true, got ", v.dump());
    e.kind = action == "reset"   ? ScriptEvent::Kind::kReset
             : action == "still" ? ScriptEvent::Kind::kStill
                                 : ScriptEvent::Kind::kErrorEstimate;
  } else if (action == "idle") {
    e.kind = ScriptEvent::Kind::kIdle;
    const double frames = number(v, at);
    if (frames < 1 || frames > 1e6 || frames != std::floor(frames))
      fail(at, ": a whole number of frames, got ", frames);
    e.frames = static_cast<int>(frames);
  } else if (action == "set") {
    e.kind = ScriptEvent::Kind::kSet;
    if (!v.is_object() || v.empty()) fail(at, ": expected an object of scene keys, got ", v.dump());
    e.settings = v;
  } else if (action == "add_point") {
    e.kind = ScriptEvent::Kind::kAddPoint;
    const auto a = numbers(v, 5, at);
    e.point = {.value = a[0], .rgba = {a[1], a[2], a[3], a[4]}};
  } else if (action == "move_point") {
    e.kind = ScriptEvent::Kind::kMovePoint;
    const auto a = numbers(v, 3, at);
    e.index = pointIndex(a[0], at);
    e.point = {.value = a[1], .rgba = {0.0, 0.0, 0.0, a[2]}};
  } else if (action == "colour_point") {
    e.kind = ScriptEvent::Kind::kColourPoint;
    const auto a = numbers(v, 4, at);
    e.index = pointIndex(a[0], at);
    e.point = {.value = 0.0, .rgba = {a[1], a[2], a[3], 1.0}};
  } else if (action == "delete_point") {
    e.kind = ScriptEvent::Kind::kDeletePoint;
    e.index = pointIndex(number(v, at), at);
  } else if (action == "screenshot" || action == "save_scene") {
    e.kind = action == "screenshot" ? ScriptEvent::Kind::kScreenshot : ScriptEvent::Kind::kSaveScene;
    if (!v.is_string() || v.get<std::string>().empty()) fail(at, ": expected a file name, got ", v.dump());
    e.path = v.get<std::string>();
  } else if (action == "border") {
    e.kind = ScriptEvent::Kind::kBorder;
    if (v == json("next")) {
      e.direction = 1;
    } else if (v == json("previous")) {
      e.direction = -1;
    } else {
      fail(at, ": expected \"next\" or \"previous\", got ", v.dump());
    }
  } else if (action == "resize") {
    e.kind = ScriptEvent::Kind::kResize;
    const auto a = numbers(v, 2, at);
    if (a[0] < 16 || a[1] < 16 || a[0] > 8192 || a[1] > 8192 || a[0] != std::floor(a[0]) || a[1] != std::floor(a[1]))
      fail(at, ": whole pixels from 16 to 8192, got ", v.dump());
    e.amount = {a[0], a[1]};
  } else if (action == "histogram_rectangle") {
    e.kind = ScriptEvent::Kind::kHistogramRectangle;
    const auto a = numbers(v, 4, at);
    if (a[0] > a[2] || a[1] > a[3]) fail(at, ": [i0, g0, i1, g1] with i0 <= i1 and g0 <= g1, got ", v.dump());
    e.region = {a[0], a[1], a[2], a[3]};
  } else if (action == "histogram_disc") {
    e.kind = ScriptEvent::Kind::kHistogramDisc;
    const auto a = numbers(v, 3, at);
    if (!(a[2] > 0.0)) fail(at, ": the radius must be positive, got ", a[2]);
    e.region = {a[0], a[1], a[2], 0.0};
  } else if (action == "pick") {
    e.kind = ScriptEvent::Kind::kPick;
    const auto a = numbers(v, 3, at);
    if (!(a[2] > 0.0)) fail(at, ": the diameter must be positive, got ", a[2]);
    e.amount = {a[0], a[1]};
    e.factor = a[2];
  }
  return e;
}

}  // namespace

std::vector<ScriptEvent> parseScript(const json& document) {
  if (!document.is_object() || !document.contains("events") || document.size() != 1)
    fail("expected an object {\"events\": [...]} and nothing else, got ", document.dump().substr(0, 80));
  const json& events = document["events"];
  if (!events.is_array()) fail("events must be an array");
  std::vector<ScriptEvent> out;
  for (std::size_t i = 0; i < events.size(); ++i) out.push_back(parseEvent(events[i], i));
  return out;
}

std::vector<ScriptEvent> loadScript(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail("script '", file.string(), "': cannot open it");
  json document;
  try {
    document = json::parse(in);
  } catch (const json::parse_error& error) {
    fail("script '", file.string(), "': not JSON: ", error.what());
  }
  try {
    return parseScript(document);
  } catch (const Error& error) {
    fail("script '", file.string(), "': ", error.what());
  }
}

std::string describe(const ScriptEvent& event) {
  return concat("event ", event.source, " (", kActions[static_cast<int>(event.kind)], ")");
}

}  // namespace voltra::view
