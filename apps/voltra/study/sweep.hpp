// What a study runs. `--sweep KEY=V1,V2,...` names one scene key and its values; the
// configurations are the cartesian product of the sweeps, each applied to the scene
// document like `--set`. Without sweeps the default design varies one factor at a time
// around the scene's own settings, each crossed with a step sweep. A "method" (a curve
// on the error-versus-time plot) is a configuration without its step.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace voltra::app {

inline constexpr std::string_view kStepKey = "step";

struct Assignment {
  std::string key;
  std::string value;  // as typed: JSON, or a bare word taken as a string (like --set)
};

struct Sweep {
  std::string key;
  std::vector<std::string> values;
};

// "step=4,2,1" or "camera.eye=[0,0,300],[0,0,400]": commas inside brackets, braces or
// quotes belong to the value. Throws voltra::Error naming what is malformed.
Sweep parseSweep(const std::string& text);
std::vector<std::string> splitTopLevel(std::string_view list);

struct Configuration {
  std::vector<Assignment> assignments;  // in the design's key order
  const std::string* find(std::string_view key) const;
};

struct Design {
  std::string name;               // "cartesian" or "one-factor-at-a-time"
  std::vector<std::string> keys;  // every key a configuration assigns, in column order
  std::vector<Configuration> configurations;
};

// Refuses a key swept twice, and products over kMaxConfigurations.
inline constexpr std::size_t kMaxConfigurations = 10000;
Design cartesianDesign(const std::vector<Sweep>& sweeps);

// The default sweeps, affordable: a baseline method (the scene's own jitter,
// interpolation, classification, skipping and early termination), then each factor
// changed alone (jitter flipped; the other interpolation; the other classification;
// skipping flipped; early termination off, 0.95, 0.99, 0.999 less the scene's), every
// method crossed with `steps`. Classification and early termination only vary for
// composite scenes, where they mean something.
Design defaultDesign(const Scene& base, const std::vector<std::string>& steps);
std::vector<std::string> defaultSteps();  // 4 voxels down to 1/16

// The value of an assignment as JSON, parsed the way --set parses it.
nlohmann::json assignmentValue(const Assignment& assignment);
// "jitter on", "nearest", "post-classification", "early termination 0.99", "key=value".
std::string describeAssignment(const Assignment& assignment);
// The method of a configuration: its assignments but the step, described and joined
// with ", "; "scene settings" when only the step is swept.
std::string methodLabel(const Configuration& configuration);

}  // namespace voltra::app
